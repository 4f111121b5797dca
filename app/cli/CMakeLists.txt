# The command line. Each sub-command lives in its own cmd_<name>.cpp and registers itself.
file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(pairlab ${cli_sources})
target_link_libraries(pairlab PRIVATE pairlab::dataset pairlab::capture pairlab::annotate
                      pairlab::formats pairlab::trainer pairlab::live CLI11::CLI11
                      nlohmann_json::nlohmann_json ${OpenCV_LIBS})
# OpenCV (already the capture library's) draws and writes the learning-curve PNG.
target_include_directories(pairlab PRIVATE ${PAIRLAB_INCLUDE_ROOT})
target_include_directories(pairlab SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
pairlab_warnings(pairlab)
