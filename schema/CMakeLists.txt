# The SQL migrations, embedded into the programs so a study file can be created or upgraded
# without the source tree. Each NNNN_name.sql is one step of PRAGMA user_version.
file(GLOB PAIRLAB_MIGRATIONS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/[0-9][0-9][0-9][0-9]_*.sql)
list(SORT PAIRLAB_MIGRATIONS)
set(generated ${CMAKE_CURRENT_BINARY_DIR}/migrations_embedded.cpp)
# "|" between the files: a ";" list would be split by the shell running the command.
string(REPLACE ";" "|" migration_files "${PAIRLAB_MIGRATIONS}")
add_custom_command(
  OUTPUT ${generated}
  COMMAND ${CMAKE_COMMAND} -DOUT=${generated} "-DFILES=${migration_files}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed.cmake
  DEPENDS ${PAIRLAB_MIGRATIONS} ${CMAKE_CURRENT_SOURCE_DIR}/embed.cmake
  COMMENT "Embedding schema migrations"
  VERBATIM)
add_library(schema STATIC ${generated} migrations.h)
add_library(pairlab::schema ALIAS schema)
target_include_directories(schema PUBLIC ${PAIRLAB_INCLUDE_ROOT})

# The version and the commit (schema/version.h), refreshed by every build: a target that always
# runs, writing the file only when the commit changed.
set(version_cpp ${CMAKE_CURRENT_BINARY_DIR}/version_generated.cpp)
add_custom_target(
  pairlab_version_stamp
  COMMAND ${CMAKE_COMMAND} -DOUT=${version_cpp} -DVERSION=${PROJECT_VERSION}
          -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/version.cmake
  BYPRODUCTS ${version_cpp}
  COMMENT "Stamping the version and commit"
  VERBATIM)
target_sources(schema PRIVATE ${version_cpp} version.h)
add_dependencies(schema pairlab_version_stamp)
