pairlab_library(formats)
find_package(tinyxml2 REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
# capture for the pair assignment rule: NTU bodies become A and B as in a live recording.
target_link_libraries(formats PUBLIC pairlab::dataset PRIVATE pairlab::capture pairlab::annotate
                      tinyxml2::tinyxml2 HDF5::HDF5)
