# Paper 2's experiments (engine/run/ha2021) through the executable: the offline session and its
# evaluation, determinism, bad input.
bcisim_test(ha2021_cli_tests SOURCES ha2021_cli_test.cpp LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(ha2021_cli_tests PRIVATE BCISIM_CLI="$<TARGET_FILE:bcisim>")
add_dependencies(ha2021_cli_tests bcisim)
# Issue 17, numerical faults: a subject whose offline evaluation throws fails alone, with its reason.
bcisim_test(ha2021_offline_failures_tests SOURCES offline_failures_test.cpp LIBS bcisim_ha2021)
# Issue 17, numerical faults in the online meal: a NaN that reaches a detector fails the open meal.
bcisim_test(ha2021_meal_faults_tests SOURCES meal_faults_test.cpp LIBS bcisim_ha2021)
