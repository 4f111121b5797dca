find_package(HDF5 REQUIRED COMPONENTS C)
# HDF5 for reading the export back through the C API, independently of the exporter's code.
pairlab_gtest(formats_test DIRS ${CMAKE_CURRENT_SOURCE_DIR} LIBS pairlab::formats pairlab::dataset
              HDF5::HDF5)
pairlab_test_paths(FILES hdf5_test.cpp DEFINITIONS PAIRLAB_TEST_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
