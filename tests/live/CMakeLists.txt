pairlab_gtest(live_test DIRS ${CMAKE_CURRENT_SOURCE_DIR}
              LIBS pairlab::live pairlab::capture pairlab::trainer cppzmq)
# The command-line test runs `pairlab live` as a child process.
if(TARGET pairlab)
  add_dependencies(live_test pairlab)
endif()
