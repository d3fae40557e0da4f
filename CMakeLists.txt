# bcisim: deterministic discrete-event testbed for hybrid BCIs driving robot arms.
# One library target per folder (see ../shared/DESIGN.md, "Layout"); arrows point down only:
# cli -> run/{rakshit2020, regression} -> run/decoding -> run -> {scenario, models/*, eeg_synth} -> kernel.
cmake_minimum_required(VERSION 3.25)
project(bcisim VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(BCISIM_BUILD_TESTS "Build the GoogleTest suite and oracle tests" ON)
option(BCISIM_BUILD_BENCH "Build the Google Benchmark programs in tests/bench" ON)

# Sanitizers (issue 17): -DBCISIM_SANITIZE=address,undefined builds everything instrumented;
# scripts/sanitize builds it with clang and runs the tests under it. Any report aborts the test
# (-fno-sanitize-recover), so a clean ctest means zero reports.
set(BCISIM_SANITIZE "" CACHE STRING "Sanitizers to build with, e.g. address,undefined (empty: none)")
# libFuzzer harnesses (tests/fuzz, clang only): the libraries get the fuzzer's coverage
# instrumentation, the harnesses link libFuzzer's main. Implies nothing about BCISIM_SANITIZE.
option(BCISIM_FUZZ "Build the libFuzzer harnesses in tests/fuzz (clang)" OFF)
if(BCISIM_SANITIZE)
  add_compile_options(-fsanitize=${BCISIM_SANITIZE} -fno-sanitize-recover=all -fno-omit-frame-pointer -gline-tables-only)
  add_link_options(-fsanitize=${BCISIM_SANITIZE})
endif()
if(BCISIM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "BCISIM_FUZZ needs clang (libFuzzer): CC=clang CXX=clang++ cmake ...")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# Determinism (DESIGN.md, "Randomness and reproducibility"): no fused multiply-add contraction,
# never -ffast-math, Eigen single-threaded.
add_compile_options(-ffp-contract=off)
add_compile_definitions(EIGEN_DONT_PARALLELIZE)

# Warnings apply to our own targets only (not to third-party headers, included as SYSTEM).
set(BCISIM_WARNINGS -Wall -Wextra -Wpedantic)

# ---- Dependencies: Debian packages only (scripts/setup installs them) -------------------------
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(SUNDIALS 6 REQUIRED COMPONENTS cvode nvecserial sunmatrixdense sunlinsoldense)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(assimp REQUIRED)
find_package(OpenSSL 3 REQUIRED COMPONENTS Crypto)  # SHA-256 of output files (engine/run/file_digest)
find_package(Threads REQUIRED)  # engine/run/parallel: independent subjects on several threads
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)  # models/dsp/fft.cpp
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)
# libsvm and liblinear ship no CMake or pkg-config files in Debian: find header and library.
find_path(LIBSVM_INCLUDE_DIR svm.h PATH_SUFFIXES libsvm REQUIRED)
find_library(LIBSVM_LIBRARY svm REQUIRED)
add_library(bcisim_external_libsvm INTERFACE)
target_include_directories(bcisim_external_libsvm SYSTEM INTERFACE ${LIBSVM_INCLUDE_DIR})
target_link_libraries(bcisim_external_libsvm INTERFACE ${LIBSVM_LIBRARY})
find_path(LIBLINEAR_INCLUDE_DIR linear.h REQUIRED)
find_library(LIBLINEAR_LIBRARY linear REQUIRED)
add_library(bcisim_external_liblinear INTERFACE)
target_include_directories(bcisim_external_liblinear SYSTEM INTERFACE ${LIBLINEAR_INCLUDE_DIR})
target_link_libraries(bcisim_external_liblinear INTERFACE ${LIBLINEAR_LIBRARY})
if(BCISIM_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
if(BCISIM_BUILD_BENCH)
  find_package(benchmark REQUIRED)
endif()

# Helper: declare a project library with our warnings and the repository root as include root,
# so that every include names its folder ("engine/kernel/time.hpp").
function(bcisim_library name)
  add_library(${name} STATIC ${ARGN})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_compile_options(${name} PRIVATE ${BCISIM_WARNINGS})
endfunction()

add_subdirectory(engine/kernel)
add_subdirectory(engine/scenario)
add_subdirectory(eeg_synth)
add_subdirectory(models/dsp)
add_subdirectory(models/numerics)
add_subdirectory(models/ml)
add_subdirectory(models/plant)
add_subdirectory(models/subject)
add_subdirectory(models/decoders)
add_subdirectory(models/arm)
add_subdirectory(models/control)
add_subdirectory(engine/run)
add_subdirectory(engine/run/decoding)
add_subdirectory(engine/run/rakshit2020)
add_subdirectory(engine/run/ha2021)
add_subdirectory(engine/run/bhattacharyya)
add_subdirectory(engine/run/realism)
add_subdirectory(engine/run/regression)
add_subdirectory(engine/cli)

if(BCISIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(BCISIM_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
