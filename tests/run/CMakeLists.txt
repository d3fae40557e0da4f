bcisim_test(run_tests
  SOURCES sampled_metrics_test.cpp output_directory_test.cpp plant_step_test.cpp synth_test.cpp decoder_evaluation_test.cpp decoders_experiment_test.cpp closed_loop_test.cpp population_scale_test.cpp csv_digest_test.cpp parallel_test.cpp calibration_cache_test.cpp
  LIBS bcisim_rakshit2020)

# The bcisim executable end to end: determinism of whole runs, exit codes, no half-written output.
bcisim_test(cli_tests SOURCES cli_test.cpp LIBS bcisim_kernel)
target_compile_definitions(cli_tests PRIVATE BCISIM_CLI="$<TARGET_FILE:bcisim>")
add_dependencies(cli_tests bcisim)

# bcisim sweep end to end: rows per grid point, identical bytes whatever -j, resumption, bad grids.
bcisim_test(sweep_tests SOURCES sweep_test.cpp LIBS nlohmann_json::nlohmann_json bcisim_run)
target_compile_definitions(sweep_tests PRIVATE BCISIM_CLI="$<TARGET_FILE:bcisim>")
add_dependencies(sweep_tests bcisim)

# bcisim regress end to end, against the committed baselines (read only) and scratch copies.
bcisim_test(regress_tests SOURCES regress_test.cpp LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(regress_tests PRIVATE BCISIM_CLI="$<TARGET_FILE:bcisim>")
add_dependencies(regress_tests bcisim)

# The regression library without processes.
add_subdirectory(regression)

# What commands do to what is on disk (--out) and when they are interrupted (SIGTERM).
bcisim_test(cli_safety_tests SOURCES cli_safety_test.cpp)
target_compile_definitions(cli_safety_tests PRIVATE BCISIM_CLI="$<TARGET_FILE:bcisim>")
add_dependencies(cli_safety_tests bcisim)

# Crash-consistent output: run, synth, evaluate and sweep killed with SIGKILL at many moments.
bcisim_test(sweep_one_point_tests SOURCES sweep_one_point_test.cpp LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(sweep_one_point_tests PRIVATE BCISIM_CLI="$<TARGET_FILE:bcisim>")
add_dependencies(sweep_one_point_tests bcisim)
bcisim_test(kill_survival_tests SOURCES kill_survival_test.cpp)
target_compile_definitions(kill_survival_tests PRIVATE BCISIM_CLI="$<TARGET_FILE:bcisim>")
add_dependencies(kill_survival_tests bcisim)

# The metric catalog (what a sweep's --metrics is checked against) against the experiments' output.
bcisim_test(metric_catalog_tests SOURCES metric_catalog_test.cpp LIBS bcisim_run bcisim_regression)

# Command-line conventions: --version, bare bcisim, --help defaults, analyze's option checks.
bcisim_test(cli_conventions_tests SOURCES cli_conventions_test.cpp LIBS bcisim_run)
target_compile_definitions(cli_conventions_tests PRIVATE BCISIM_CLI="$<TARGET_FILE:bcisim>")
add_dependencies(cli_conventions_tests bcisim)
# The main job's comparison table (scripts/comparison_table.py) on hand-made metrics.json files.
add_test(NAME comparison_table COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_comparison_table.py)

# The real-data benchmarks of the shared brain (engine/run/realism).
bcisim_test(realism_tests SOURCES realism_test.cpp LIBS bcisim_realism)
# Issue 17, numerical faults: a (benchmark, subject) session whose evaluation throws fails alone.
bcisim_test(realism_failures_tests SOURCES realism_failures_test.cpp LIBS bcisim_realism)

add_subdirectory(rakshit2020)
add_subdirectory(ha2021)
add_subdirectory(bhattacharyya)

# Resource limits (issue 17 part 6): the estimate of a run's files and memory against small runs
# of every kind, the refusal before anything is written, in the library and through bcisim.
bcisim_test(resource_limit_tests SOURCES resource_estimate_test.cpp LIBS bcisim_rakshit2020 bcisim_ha2021 bcisim_bhattacharyya)
target_compile_definitions(resource_limit_tests PRIVATE BCISIM_CLI="$<TARGET_FILE:bcisim>")
add_dependencies(resource_limit_tests bcisim)
