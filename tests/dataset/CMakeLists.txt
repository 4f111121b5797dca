pairlab_gtest(dataset_test DIRS ${CMAKE_CURRENT_SOURCE_DIR} LIBS pairlab::dataset)
