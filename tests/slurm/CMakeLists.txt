# A real single-node Slurm cluster, started and stopped by the test, runs a small study through
# `armswing study --backend slurm`; skipped (exit 77) where Slurm or munge is missing or its
# daemons cannot start.
add_test(NAME SlurmCluster.StudyByteIdenticalToLocal
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_study_test.sh $<TARGET_FILE:armswing> ${CMAKE_SOURCE_DIR})
set_tests_properties(SlurmCluster.StudyByteIdenticalToLocal PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)
