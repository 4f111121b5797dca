pairlab_gtest(annotate_test DIRS ${CMAKE_CURRENT_SOURCE_DIR} LIBS pairlab::annotate pairlab::capture)
