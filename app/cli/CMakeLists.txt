# The command line. Each sub-command lives in its own cmd_<name>.cpp and registers itself. The
# commands are an object library so the tests and the fuzzer build the very same CLI11 tree the
# program parses with (every object kept: each registers itself from a static initialiser).
file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM cli_sources ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(pairlab_cli_commands OBJECT ${cli_sources})
target_link_libraries(pairlab_cli_commands PUBLIC pairlab::dataset pairlab::capture
                      pairlab::annotate pairlab::formats pairlab::trainer pairlab::live
                      CLI11::CLI11 nlohmann_json::nlohmann_json ${OpenCV_LIBS})
# OpenCV (already the capture library's) draws and writes the learning-curve PNG.
target_include_directories(pairlab_cli_commands PUBLIC ${PAIRLAB_INCLUDE_ROOT})
target_include_directories(pairlab_cli_commands SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
pairlab_warnings(pairlab_cli_commands)
add_library(pairlab::cli_commands ALIAS pairlab_cli_commands)

add_executable(pairlab main.cpp)
target_link_libraries(pairlab PRIVATE pairlab_cli_commands)
pairlab_warnings(pairlab)
include(GNUInstallDirs)
install(TARGETS pairlab RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
