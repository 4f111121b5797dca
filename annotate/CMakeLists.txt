pairlab_library(annotate)
    target_link_libraries(annotate PUBLIC pairlab::dataset PRIVATE nlohmann_json::nlohmann_json)
