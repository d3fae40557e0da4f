# bcisim_run: the driver (the experiment registry and execute(), the output directory, sweeps)
# and what every system's experiments share: scenario sections -> model options, CSV, SHA-256,
# the version, the metric catalogue. It knows no experiment: the systems below register theirs.
#   engine/run/decoding     bcisim_run_decoding: calibration sessions, online decoding, the decoder
#                           catalogue and the calibration cache, offline evaluation
#   engine/run/rakshit2020  bcisim_rakshit2020: paper 1's experiments
#   engine/run/ha2021       bcisim_ha2021: paper 2's experiments
#   engine/run/realism      bcisim_realism: the real-data benchmarks of the shared brain
#   engine/run/regression   bcisim_regression: bcisim regress
bcisim_library(bcisim_run
  output_directory.cpp
  file_digest.cpp
  build_info.cpp
  csv.cpp
  metric_catalog.cpp
  scenario_mapping.cpp
  run_scenario.cpp
  resource_estimate.cpp
  scripted_session.cpp
  session_recording.cpp
  sweep.cpp
  parallel.cpp
  subject_failures.cpp)
target_link_libraries(bcisim_run PUBLIC bcisim_scenario bcisim_plant bcisim_eeg bcisim_subject bcisim_kernel nlohmann_json::nlohmann_json OpenSSL::Crypto Threads::Threads)

# The version and git revision (engine/run/build_info.hpp), regenerated at every build.
set(BCISIM_BUILD_INFO_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated)
add_custom_target(bcisim_build_info
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${BCISIM_BUILD_INFO_DIR}/bcisim_build_info.h
          -DVERSION=${PROJECT_VERSION} -P ${CMAKE_CURRENT_SOURCE_DIR}/build_info.cmake
  BYPRODUCTS ${BCISIM_BUILD_INFO_DIR}/bcisim_build_info.h
  COMMENT "bcisim version and git revision")
add_dependencies(bcisim_run bcisim_build_info)
target_include_directories(bcisim_run PRIVATE ${BCISIM_BUILD_INFO_DIR})
