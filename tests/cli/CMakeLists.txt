pairlab_gtest(cli_test DIRS ${CMAKE_CURRENT_SOURCE_DIR} LIBS pairlab::dataset pairlab::capture nlohmann_json::nlohmann_json)
add_dependencies(cli_test pairlab)
# The torture test keeps the real studio open beside the command line.
if(TARGET pairlab-studio)
  add_dependencies(cli_test pairlab-studio)
endif()

# The commands on a server study, against the PostgreSQL cluster of the dataset suite's fixture.
add_test(NAME postgresql.cli.CommandsWorkOnAServerStudyAndRefuseAPasswordInTheLocation
         COMMAND bash ${CMAKE_SOURCE_DIR}/tests/server/cli_server_test.sh ${CMAKE_BINARY_DIR}/pg-cluster
                 $<TARGET_FILE:pairlab>)
set_tests_properties(
  postgresql.cli.CommandsWorkOnAServerStudyAndRefuseAPasswordInTheLocation
  PROPERTIES FIXTURES_REQUIRED postgresql SKIP_RETURN_CODE 77 LABELS cli_test)
