pairlab_gtest(cli_test DIRS ${CMAKE_CURRENT_SOURCE_DIR} LIBS pairlab::dataset pairlab::capture nlohmann_json::nlohmann_json)
add_dependencies(cli_test pairlab)
# The torture test keeps the real studio open beside the command line.
if(TARGET pairlab-studio)
  add_dependencies(cli_test pairlab-studio)
endif()
