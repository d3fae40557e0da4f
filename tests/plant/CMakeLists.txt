# plant_tests: DC motor (CVODE) and linear analysis of Section IV.
bcisim_test(plant_tests
  SOURCES
    dc_motor_test.cpp
    transfer_function_test.cpp
    routh_hurwitz_test.cpp
    stability_margin_test.cpp
    step_response_test.cpp
    root_locus_csv_test.cpp
  LIBS bcisim_plant)
