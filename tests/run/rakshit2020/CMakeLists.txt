# The parts of paper 1's closed loop (engine/run/rakshit2020) with their own state, and what
# numerical faults do to a run of it (issue 17).
bcisim_test(rakshit2020_tests SOURCES bci_sequencer_test.cpp movement_record_test.cpp numerical_faults_test.cpp LIBS bcisim_rakshit2020)
