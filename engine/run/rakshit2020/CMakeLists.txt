# bcisim_rakshit2020: the experiments of Rakshit, Konar, Nagar 2020 (experiments.hpp lists them)
# and what only they use: the Section IV linear analysis, the sampled step metrics, the closed
# loop's arm.
bcisim_library(bcisim_rakshit2020
  linear_analysis.cpp
  sampled_metrics.cpp
  plant_step_experiment.cpp
  synth_experiment.cpp
  decoders_experiment.cpp
  closed_loop_arm.cpp
  bci_sequencer.cpp
  movement_record.cpp
  closed_loop_trial.cpp
  closed_loop_experiment.cpp
  calibration_warmup.cpp
  experiments.cpp)
target_link_libraries(bcisim_rakshit2020 PUBLIC bcisim_run bcisim_run_decoding bcisim_control_rakshit2020 bcisim_arm bcisim_plant)
