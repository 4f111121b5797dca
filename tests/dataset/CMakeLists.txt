pairlab_gtest(dataset_test DIRS ${CMAKE_CURRENT_SOURCE_DIR} LIBS pairlab::dataset pairlab_fault_vfs
              SQLite::SQLite3)
pairlab_test_paths(FILES backend.cpp layout_test.cpp DEFINITIONS PAIRLAB_TEST_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# The same suite once more against a PostgreSQL server: ctest starts a private cluster with
# scripts/pg-cluster.sh before the first of these tests and stops it after the last (a CTest
# fixture, so `ctest -R` of any of them brings the cluster along). Without the server programs
# the cluster is only noted as missing and every test says so as it skips.
# Every suite runs here, its studies made by testing::study_at() (backend.h), except what is
# inherently about a file (docs/server.md, "What stays file-only"):
#   StudyFileRefusal, StudyFileUpgrade, StudyFileFormat: the file's header, its application id
#     and WAL, hand-made files of older versions, raw SQLite on the file (the server's own
#     twin of the raw-SQL rules is EngineRules);
#   ReadOnlyStudy (but ReaderSeesWhatAWriterCommittedMeanwhile): file permissions, read-only
#     folders and the -shm file;
#   DamagedStudy: overwritten SQLite pages and SQLite's integrity check;
#   StudyUpgrade: a version-one study file written by hand;
#   StudyBuild: a new file built aside and renamed into place;
#   StudyBackup: SQLite's online backup of a file (pg_dump on a server);
#   FaultVfs, FaultVfsPlan: SQLite's fault-injection VFS (a full disk under the file).
set(file_only_suites
    "StudyFileRefusal.*:StudyFileUpgrade.*:StudyFileFormat.*:ReadOnlyStudy.IsReadFromAReadOnlyFolderWithoutLeavingFiles:ReadOnlyStudy.WriteProtectedStudyIsReadWithoutLeavingAShmThatWouldBlockWritersLater:DamagedStudy.*:StudyUpgrade.*:StudyBuild.*:StudyBackup.*:FaultVfs.*:FaultVfsPlan.*"
)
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
  TEST_FILTER "-${file_only_suites}"
  DISCOVERY_TIMEOUT 60
  PROPERTIES LABELS dataset_test FIXTURES_REQUIRED postgresql
             ENVIRONMENT "PAIRLAB_TEST_POSTGRESQL=${pg_cluster}")
# Least privilege on the server (scripts/pg-roles.sh), through psql as a lab's other clients.
add_test(NAME postgresql.roles.AnAnnotatorAnnotatesAndCannotAddChangeOrDeleteTakes
         COMMAND bash ${CMAKE_SOURCE_DIR}/tests/server/roles_test.sh ${pg_cluster})
set_tests_properties(
  postgresql.roles.AnAnnotatorAnnotatesAndCannotAddChangeOrDeleteTakes
  PROPERTIES FIXTURES_REQUIRED postgresql SKIP_RETURN_CODE 77 LABELS dataset_test)
