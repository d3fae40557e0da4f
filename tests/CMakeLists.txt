# Tests mirror the source folders. Each sub-folder declares its own test executables with
# bcisim_test(); oracle tests (tests/oracle) run /usr/bin/python3 with Debian's scientific stack.
include(GoogleTest)

function(bcisim_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_compile_options(${name} PRIVATE ${BCISIM_WARNINGS})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})  # "tests/run/cli_process.hpp"
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    BCISIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    BCISIM_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(kernel)
add_subdirectory(scenario)
add_subdirectory(eeg_synth)
add_subdirectory(dsp)
add_subdirectory(numerics)
add_subdirectory(ml)
add_subdirectory(plant)
add_subdirectory(subject)
add_subdirectory(decoders)
add_subdirectory(arm)
add_subdirectory(control)
add_subdirectory(run)
# The Python oracle and lint tests check figures and source text, which instrumentation does not
# change, and the cluster tests check that Slurm and GNU parallel give the bytes of a local sweep
# (the same bcisim code as tests/run's sweep tests): the sanitizer build (scripts/sanitize)
# leaves them to the normal build.
if(NOT BCISIM_SANITIZE)
  add_subdirectory(oracle)
  add_subdirectory(lint)
  add_subdirectory(cluster)
endif()
if(BCISIM_BUILD_BENCH)
  add_subdirectory(bench)
endif()
