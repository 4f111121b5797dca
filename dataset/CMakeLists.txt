pairlab_library(dataset)
target_link_libraries(dataset PUBLIC Eigen3::Eigen pairlab::schema
                      PRIVATE SQLiteCpp SQLite::SQLite3 nlohmann_json::nlohmann_json)
