pairlab_library(formats)
find_package(tinyxml2 REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
# No capture: the pair assignment (NTU bodies become A and B as in a live recording) is
# dataset's (dataset/pair_assignment.h).
target_link_libraries(formats PUBLIC pairlab::dataset PRIVATE pairlab::annotate
                      tinyxml2::tinyxml2 HDF5::HDF5)
