# The parts of paper 1's closed loop (engine/run/rakshit2020) with their own state.
bcisim_test(rakshit2020_tests SOURCES bci_sequencer_test.cpp movement_record_test.cpp LIBS bcisim_rakshit2020)
