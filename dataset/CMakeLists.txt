pairlab_library(dataset)
target_link_libraries(dataset PUBLIC Eigen3::Eigen pairlab::schema
                      PRIVATE SQLiteCpp SQLite::SQLite3 ${LIBPQ_LINK_LIBRARIES}
                              nlohmann_json::nlohmann_json)
# libpq's headers only where libpq is used: the other sources compile as before.
set_source_files_properties(storage_postgresql.cpp study_location.cpp PROPERTIES COMPILE_OPTIONS
                                                              "-isystem;${LIBPQ_INCLUDE_DIRS}")
