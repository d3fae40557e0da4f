# bcisim_subject: the simulated person: cue protocols it follows, and, in the closed loop, intention,
# attention and perception of the device, turned into source activations of eeg_synth.
bcisim_library(bcisim_subject
  calibration_protocol.cpp
  crossing_perception.cpp
  link_choice.cpp
  link_task_person.cpp)
target_link_libraries(bcisim_subject PUBLIC bcisim_eeg bcisim_kernel)
