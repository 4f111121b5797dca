pairlab_gtest(cli_test DIRS ${CMAKE_CURRENT_SOURCE_DIR} LIBS pairlab::dataset pairlab::capture)
add_dependencies(cli_test pairlab)
