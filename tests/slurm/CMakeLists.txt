# A one-node Slurm on localhost (scripts/slurm-local, issue 20): an array, a dependency and a
# scancel on a real cluster. Root only (77 = skipped otherwise); one cluster at a time.
add_test(NAME slurm.local_cluster COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/local_cluster_test.sh)
set_tests_properties(slurm.local_cluster PROPERTIES
                     RESOURCE_LOCK slurm LABELS slurm TIMEOUT 180 SKIP_RETURN_CODE 77)

# bake set --slurm against a local bake of the same set, with a cancelled task and a rerun.
add_test(NAME slurm.bake_set COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/set_slurm_test.sh $<TARGET_FILE:bake>)
set_tests_properties(slurm.bake_set PROPERTIES
                     RESOURCE_LOCK slurm LABELS slurm TIMEOUT 300 SKIP_RETURN_CODE 77)
