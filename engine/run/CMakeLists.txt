# bcisim_run: assembles experiments from a scenario, computes metrics, writes the output directory.
bcisim_library(bcisim_run
  output_directory.cpp
  file_digest.cpp
  build_info.cpp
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

# The version and git revision (engine/run/build_info.hpp), regenerated at every build.
set(BCISIM_BUILD_INFO_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated)
add_custom_target(bcisim_build_info
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${BCISIM_BUILD_INFO_DIR}/bcisim_build_info.h
          -DVERSION=${PROJECT_VERSION} -P ${CMAKE_CURRENT_SOURCE_DIR}/build_info.cmake
  BYPRODUCTS ${BCISIM_BUILD_INFO_DIR}/bcisim_build_info.h
  COMMENT "bcisim version and git revision")
add_dependencies(bcisim_run bcisim_build_info)
target_include_directories(bcisim_run PRIVATE ${BCISIM_BUILD_INFO_DIR})
