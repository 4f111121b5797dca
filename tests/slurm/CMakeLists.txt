# The private Slurm cluster (scripts/slurm-cluster.sh) the cluster tests submit to: started
# once for the suite by a fixture, skipped with its reason where slurm-wlm and munge are missing.
set(slurm_cluster ${CMAKE_BINARY_DIR}/slurm-cluster)
add_test(NAME slurm.cluster_start COMMAND env PAIRLAB_SLURM_ALLOW_MISSING=1
                                          ${CMAKE_SOURCE_DIR}/scripts/slurm-cluster.sh start ${slurm_cluster})
add_test(NAME slurm.cluster_stop COMMAND ${CMAKE_SOURCE_DIR}/scripts/slurm-cluster.sh stop
                                         ${slurm_cluster})
set_tests_properties(slurm.cluster_start PROPERTIES FIXTURES_SETUP slurm LABELS slurm_test)
set_tests_properties(slurm.cluster_stop PROPERTIES FIXTURES_CLEANUP slurm LABELS slurm_test)

add_test(NAME slurm.AnArrayJobRunsEachTaskOnceOnThePrivateCluster
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/array_job_test.sh ${slurm_cluster})
set_tests_properties(
  slurm.AnArrayJobRunsEachTaskOnceOnThePrivateCluster
  PROPERTIES FIXTURES_REQUIRED slurm SKIP_RETURN_CODE 77 LABELS slurm_test)

# A cluster of its own: stopping it must not leave a job's processes behind.
add_test(NAME slurm.StoppingTheClusterEndsTheJobsStillRunning
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/stop_with_running_job_test.sh
                 ${CMAKE_SOURCE_DIR}/scripts/slurm-cluster.sh ${CMAKE_CURRENT_BINARY_DIR}/stop-test)
set_tests_properties(slurm.StoppingTheClusterEndsTheJobsStillRunning
                     PROPERTIES SKIP_RETURN_CODE 77 LABELS slurm_test)

# What a --slurm job's tasks run, refused for a login without a trainer's grants.
add_test(NAME postgresql.slurm.AWorkerWhoseLoginMayNotWriteRunsIsRefused
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/worker_role_test.sh ${CMAKE_BINARY_DIR}/pg-cluster
                 $<TARGET_FILE:pairlab>)
set_tests_properties(
  postgresql.slurm.AWorkerWhoseLoginMayNotWriteRunsIsRefused
  PROPERTIES FIXTURES_REQUIRED postgresql SKIP_RETURN_CODE 77 LABELS slurm_test)
