bcisim_test(run_tests
  SOURCES sampled_metrics_test.cpp output_directory_test.cpp plant_step_test.cpp synth_test.cpp decoder_evaluation_test.cpp decoders_experiment_test.cpp
  LIBS bcisim_run)

# The bcisim executable end to end: determinism of whole runs, exit codes, no half-written output.
bcisim_test(cli_tests SOURCES cli_test.cpp LIBS bcisim_kernel)
target_compile_definitions(cli_tests PRIVATE BCISIM_CLI="$<TARGET_FILE:bcisim>")
add_dependencies(cli_tests bcisim)
