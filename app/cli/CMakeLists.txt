# The command line. Each sub-command lives in its own cmd_<name>.cpp and registers itself.
file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(pairlab ${cli_sources})
target_link_libraries(pairlab PRIVATE pairlab::dataset pairlab::capture pairlab::annotate
                      pairlab::formats pairlab::trainer pairlab::live CLI11::CLI11
                      nlohmann_json::nlohmann_json)
target_include_directories(pairlab PRIVATE ${PAIRLAB_INCLUDE_ROOT})
pairlab_warnings(pairlab)
