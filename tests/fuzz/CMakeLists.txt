# libFuzzer harnesses (issue 17; tests/fuzz/README.md). Built only with -DBCISIM_FUZZ=ON and
# clang (scripts/sanitize builds them, with ASan and UBSan); run them with scripts/fuzz.
add_library(bcisim_fuzz_support STATIC fuzz_support.cpp)
target_include_directories(bcisim_fuzz_support PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(bcisim_fuzz_support PRIVATE BCISIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

function(bcisim_fuzzer name)
  cmake_parse_arguments(F "" "" "LIBS" ${ARGN})
  add_executable(${name} ${name}.cpp)
  target_compile_options(${name} PRIVATE ${BCISIM_WARNINGS})
  target_compile_definitions(${name} PRIVATE BCISIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(${name} PRIVATE bcisim_fuzz_support ${F_LIBS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

bcisim_fuzzer(fuzz_scenario_loader LIBS bcisim_scenario)
bcisim_fuzzer(fuzz_overrides LIBS bcisim_scenario bcisim_run)
bcisim_fuzzer(fuzz_edf_reader LIBS bcisim_eeg)
bcisim_fuzzer(fuzz_urdf_loader LIBS bcisim_arm)
bcisim_fuzzer(fuzz_run_outputs LIBS bcisim_regression bcisim_run)
bcisim_fuzzer(fuzz_calibration_cache LIBS bcisim_run_decoding bcisim_run)
