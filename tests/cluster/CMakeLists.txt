# Issue 18: a sweep run point by point through the real external engines gives the bytes of
# `bcisim sweep -j 2`. One script, two tests, so a failure names the engine:
#   cluster_slurm_sweep     a single-node Slurm cluster (munged, slurmctld, slurmd of Debian's
#                           slurm-wlm on 127.0.0.1, started in a temporary directory by
#                           scripts/slurm/local-cluster and stopped at the end) runs the sweep through
#                           scripts/slurm/submit; needs root, else exits 77 = Skipped (~25 s)
#   cluster_parallel_sweep  GNU parallel over points.txt, --resume and a rerun after a lost point (~1 s)
# slurm-wlm, munge and parallel come from scripts/setup --tests. RUN_SERIAL: both use the two cores,
# and the Slurm test's timing figures (printed as "timing:" lines) mean something only alone.
foreach(engine slurm parallel)
  add_test(NAME cluster_${engine}_sweep
           COMMAND /bin/bash ${CMAKE_CURRENT_SOURCE_DIR}/cluster_sweep_test.sh ${engine}
                   $<TARGET_FILE:bcisim> ${PROJECT_SOURCE_DIR})
endforeach()
set_tests_properties(cluster_slurm_sweep PROPERTIES SKIP_RETURN_CODE 77 RUN_SERIAL TRUE TIMEOUT 300)
set_tests_properties(cluster_parallel_sweep PROPERTIES RUN_SERIAL TRUE TIMEOUT 120)
