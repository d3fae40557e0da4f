# Paper 3's experiments (engine/run/bhattacharyya) through the executable: the training sessions
# as EDF+, the offline evaluation's Table 2 and Friedman test, determinism, bad input.
bcisim_test(bhattacharyya_cli_tests SOURCES bhattacharyya_cli_test.cpp LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(bhattacharyya_cli_tests PRIVATE BCISIM_CLI="$<TARGET_FILE:bcisim>")
add_dependencies(bhattacharyya_cli_tests bcisim)
# Issue 17, numerical faults: a subject whose offline evaluation throws fails alone, with its
# reason, and is left out of Table 2's means and the Friedman test.
bcisim_test(bhattacharyya_offline_failures_tests SOURCES offline_failures_test.cpp LIBS bcisim_bhattacharyya)
# Issue 17, numerical faults in the online loop: a NaN that reaches the MI decoder fails the run.
bcisim_test(bhattacharyya_online_faults_tests SOURCES online_faults_test.cpp LIBS bcisim_bhattacharyya)
