# bcisim_run: assembles experiments from a scenario, computes metrics, writes the output directory.
bcisim_library(bcisim_run
  output_directory.cpp
  file_digest.cpp
  csv.cpp
  metric_catalog.cpp
  sampled_metrics.cpp
  linear_analysis.cpp
  scenario_mapping.cpp
  plant_step_experiment.cpp
  calibration_session.cpp
  decoder_evaluation.cpp
  decoder_catalog.cpp
  decoders_experiment.cpp
  synth_experiment.cpp
  online_decoding.cpp
  closed_loop_arm.cpp
  closed_loop_experiment.cpp
  run_scenario.cpp
  sweep.cpp)
target_link_libraries(bcisim_run PUBLIC bcisim_scenario bcisim_plant bcisim_eeg bcisim_subject bcisim_decoders bcisim_control bcisim_arm bcisim_kernel nlohmann_json::nlohmann_json OpenSSL::Crypto)
