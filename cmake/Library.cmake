# pairlab_library(name DIRS dir...): one library per top-level folder, from the .cpp files of
# the folder and the sub-folders named, with the pairlab::name alias and the project warnings.
function(pairlab_library name)
  cmake_parse_arguments(ARG "" "" "DIRS" ${ARGN})
  set(sources)
  foreach(dir . ${ARG_DIRS})
    file(GLOB found CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
    list(APPEND sources ${found})
  endforeach()
  if(NOT sources)
    # A folder without sources yet (headers only) still builds as a library.
    set(empty ${CMAKE_CURRENT_BINARY_DIR}/${name}_empty.cpp)
    file(WRITE ${empty} "// ${name} has no sources of its own yet\n")
    set(sources ${empty})
  endif()
  add_library(${name} STATIC ${sources})
  add_library(pairlab::${name} ALIAS ${name})
  target_include_directories(${name} PUBLIC ${PAIRLAB_INCLUDE_ROOT})
  set_target_properties(${name} PROPERTIES LINKER_LANGUAGE CXX)
  pairlab_warnings(${name})
endfunction()

# pairlab_test(name SOURCES... LIBS...): a GoogleTest program registered with CTest.
function(pairlab_gtest name)
  cmake_parse_arguments(ARG "" "" "DIRS;LIBS" ${ARGN})
  set(sources)
  foreach(dir ${ARG_DIRS})
    file(GLOB found CONFIGURE_DEPENDS ${dir}/*.cpp)
    list(APPEND sources ${found})
  endforeach()
  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main GTest::gmock)
  pairlab_warnings(${name})
  # Where tests find the programs and the committed fixtures. Compiled in as well as set in
  # the environment: gtest_discover_tests cannot carry more than one ENVIRONMENT entry.
  target_compile_definitions(${name} PRIVATE PAIRLAB_TEST_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${name} ENVIRONMENT
                       "PAIRLAB_BUILD_DIR=${CMAKE_BINARY_DIR}")
endfunction()
