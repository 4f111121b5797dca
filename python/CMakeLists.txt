# import pairlab: the study, its takes as NumPy arrays, the training set and a stored model's
# generator for Python, as a thin adapter over the same libraries the CLI uses (pybind11 from
# Debian; docs/python.md). Built for the system's python3, the one python3-pairlab installs into.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The python3 the module is built for")
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.10 CONFIG REQUIRED)

file(GLOB python_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# NO_EXTRAS: no link-time optimisation or stripping of its own (the package strips the debug
# symbols into a -dbgsym package); the symbols stay hidden all the same.
pybind11_add_module(pairlab_python MODULE NO_EXTRAS ${python_sources})
set_target_properties(pairlab_python PROPERTIES OUTPUT_NAME pairlab CXX_VISIBILITY_PRESET hidden
                                                VISIBILITY_INLINES_HIDDEN ON)
target_include_directories(pairlab_python PRIVATE ${PAIRLAB_INCLUDE_ROOT})
target_link_libraries(pairlab_python PRIVATE pairlab::dataset pairlab::annotate pairlab::trainer)
pairlab_warnings(pairlab_python)

set(PAIRLAB_PYTHON_DIR lib/python3/dist-packages CACHE STRING
    "Where `import pairlab` is installed, under the prefix (Debian's place for python3)")
install(TARGETS pairlab_python LIBRARY DESTINATION ${PAIRLAB_PYTHON_DIR} COMPONENT python)
