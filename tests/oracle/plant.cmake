# ---- plant: G1/G2, closed-loop poles, margin, linear step response, CVODE motor ---------------
add_executable(plant_oracle_dump plant_oracle_dump.cpp)
target_compile_options(plant_oracle_dump PRIVATE ${BCISIM_WARNINGS})
target_link_libraries(plant_oracle_dump PRIVATE bcisim_plant)
bcisim_oracle(oracle_plant test_plant_oracle.py plant_oracle_dump)
