# trainer: the training set is asserted on as the trainer receives it (trainer::run_clips).
pairlab_gtest(annotate_test DIRS ${CMAKE_CURRENT_SOURCE_DIR} LIBS pairlab::annotate pairlab::capture
              pairlab::trainer)
