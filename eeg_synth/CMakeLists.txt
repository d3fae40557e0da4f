# bcisim_eeg: the simulated brain's signals (montage, head model, sources, subject profiles,
# generator, amplifier ring buffer, EDF+ writer). Depends on the kernel (time, random streams)
# and Eigen. Sources are globbed: several engineers add files here in parallel.
file(GLOB BCISIM_EEG_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
bcisim_library(bcisim_eeg ${BCISIM_EEG_SOURCES})
target_link_libraries(bcisim_eeg PUBLIC bcisim_kernel Eigen3::Eigen)
