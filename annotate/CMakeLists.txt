pairlab_library(annotate)
target_link_libraries(annotate PUBLIC pairlab::dataset)
