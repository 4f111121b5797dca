pairlab_gtest(capture_test DIRS ${CMAKE_CURRENT_SOURCE_DIR} LIBS pairlab::capture)
