# ---- synth: `bcisim synth` recordings read back by MNE (channel names, rate, annotations = the
# event log, finite microvolt samples) ---------------------------------------------------------
add_test(NAME oracle_synth_mne
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_synth_oracle.py
                 $<TARGET_FILE:bcisim> ${PROJECT_SOURCE_DIR}/scenarios/rakshit2020_calibration.yaml
                 ${CMAKE_CURRENT_BINARY_DIR}/synth_oracle_run)
