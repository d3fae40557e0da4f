# The bcisim executable (CLI11).
add_executable(bcisim main.cpp commands.cpp sweep_command.cpp cache_command.cpp regress_command.cpp child_process.cpp interrupts.cpp experiments.cpp)
target_compile_options(bcisim PRIVATE ${BCISIM_WARNINGS})
find_package(Threads REQUIRED)
target_link_libraries(bcisim PRIVATE bcisim_run bcisim_rakshit2020 bcisim_ha2021 bcisim_bhattacharyya bcisim_realism bcisim_regression bcisim_eeg CLI11::CLI11 Threads::Threads)
