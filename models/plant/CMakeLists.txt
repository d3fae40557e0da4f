# bcisim_plant: the DC motor of eq. (18) integrated by CVODE, and the linear analysis of
# Section IV (transfer functions G1/G2, Routh-Hurwitz, root locus, stability margin, step metrics).
# Depends on Eigen, SUNDIALS and the kernel's number formatter (failure reasons); time arrives as
# seconds computed by the caller from integer nanoseconds.
bcisim_library(bcisim_plant
  dc_motor_params.cpp
  dc_motor.cpp
  polynomial.cpp
  transfer_function.cpp
  paper_transfer_functions.cpp
  routh_hurwitz.cpp
  root_locus.cpp
  root_locus_csv.cpp
  step_response.cpp)
target_link_libraries(bcisim_plant PUBLIC
  bcisim_kernel  # text_format.hpp only (failure reasons)
  Eigen3::Eigen
  SUNDIALS::cvode
  SUNDIALS::nvecserial
  SUNDIALS::sunmatrixdense
  SUNDIALS::sunlinsoldense)
