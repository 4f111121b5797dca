# The SQL migrations, embedded into the programs so a study can be created or upgraded without
# the source tree. Each NNNN_name.sql is one step of the schema version, in SQLite's dialect
# here and in PostgreSQL's in postgresql/ (the same numbers and names: a test keeps them so).
function(pairlab_embed_migrations folder function_name output)
  file(GLOB files CONFIGURE_DEPENDS ${folder}/[0-9][0-9][0-9][0-9]_*.sql)
  list(SORT files)
  # "|" between the files: a ";" list would be split by the shell running the command.
  string(REPLACE ";" "|" migration_files "${files}")
  add_custom_command(
    OUTPUT ${output}
    COMMAND ${CMAKE_COMMAND} -DOUT=${output} "-DFILES=${migration_files}"
            -DFUNCTION=${function_name} -P ${CMAKE_CURRENT_SOURCE_DIR}/embed.cmake
    DEPENDS ${files} ${CMAKE_CURRENT_SOURCE_DIR}/embed.cmake
    COMMENT "Embedding schema migrations (${function_name})"
    VERBATIM)
endfunction()
set(generated ${CMAKE_CURRENT_BINARY_DIR}/migrations_embedded.cpp)
set(generated_postgresql ${CMAKE_CURRENT_BINARY_DIR}/migrations_postgresql_embedded.cpp)
pairlab_embed_migrations(${CMAKE_CURRENT_SOURCE_DIR} migrations ${generated})
pairlab_embed_migrations(${CMAKE_CURRENT_SOURCE_DIR}/postgresql postgresql_migrations
                         ${generated_postgresql})
add_library(schema STATIC ${generated} ${generated_postgresql} migrations.h)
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
