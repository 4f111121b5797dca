pairlab_gtest(dataset_test DIRS ${CMAKE_CURRENT_SOURCE_DIR} LIBS pairlab::dataset)
pairlab_test_paths(FILES backend.cpp layout_test.cpp DEFINITIONS PAIRLAB_TEST_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# The same suite once more against a PostgreSQL server: ctest starts a private cluster with
# scripts/pg-cluster.sh before the first of these tests and stops it after the last (a CTest
# fixture, so `ctest -R` of any of them brings the cluster along). Without the server programs
# the cluster is only noted as missing and every test says so as it skips.
# The suites whose studies come from testing::study_at() (backend.h) run here; the others
# still make files (docs/decisions/2026-12-21-storage-backends.md says how the rest move over).
set(pg_cluster ${CMAKE_BINARY_DIR}/pg-cluster)
add_test(NAME postgresql.cluster_start
         COMMAND env PAIRLAB_PG_ALLOW_MISSING=1 ${CMAKE_SOURCE_DIR}/scripts/pg-cluster.sh start
                 ${pg_cluster})
add_test(NAME postgresql.cluster_stop COMMAND ${CMAKE_SOURCE_DIR}/scripts/pg-cluster.sh stop
                                              ${pg_cluster})
set_tests_properties(postgresql.cluster_start PROPERTIES FIXTURES_SETUP postgresql LABELS
                                                         dataset_test)
set_tests_properties(postgresql.cluster_stop PROPERTIES FIXTURES_CLEANUP postgresql LABELS
                                                        dataset_test)
gtest_discover_tests(
  dataset_test
  TEST_PREFIX "postgresql."
  TEST_FILTER
    "StudyLocationText.*:StudySchemaTwins.*:PostgresqlPlaceholders.*:EngineRules.*:StudyCopy.*:StudyConcurrency.*:StaleRecordings.*:Annotations.*:CsvExportFolder.*:CsvExportPrivacy.*:CsvImportTakes.*:SafeNames.*"
  DISCOVERY_TIMEOUT 60
  PROPERTIES LABELS dataset_test FIXTURES_REQUIRED postgresql
             ENVIRONMENT "PAIRLAB_TEST_POSTGRESQL=${pg_cluster}")
# Least privilege on the server (scripts/pg-roles.sh), through psql as a lab's other clients.
add_test(NAME postgresql.roles.AnAnnotatorAnnotatesAndCannotAddChangeOrDeleteTakes
         COMMAND bash ${CMAKE_SOURCE_DIR}/tests/server/roles_test.sh ${pg_cluster})
set_tests_properties(
  postgresql.roles.AnAnnotatorAnnotatesAndCannotAddChangeOrDeleteTakes
  PROPERTIES FIXTURES_REQUIRED postgresql SKIP_RETURN_CODE 77 LABELS dataset_test)
