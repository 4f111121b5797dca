pairlab_library(trainer)
target_link_libraries(trainer PUBLIC pairlab::dataset Threads::Threads
                      PRIVATE nlohmann_json::nlohmann_json)
