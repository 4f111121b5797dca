pairlab_gtest(formats_test DIRS ${CMAKE_CURRENT_SOURCE_DIR} LIBS pairlab::formats pairlab::dataset)
