# Oracle tests: a small C++ program dumps bcisim results as JSON and /usr/bin/python3 compares
# them with numpy/scipy (independent implementations). The scripts FAIL (never skip) when numpy
# or scipy is missing. To add an oracle: add_executable + bcisim_oracle(name script target).
function(bcisim_oracle name script dump_target)
  add_test(NAME ${name}
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/${script}
                   $<TARGET_FILE:${dump_target}>)
endfunction()

# ---- plant: G1/G2, closed-loop poles, margin, linear step response, CVODE motor ---------------
add_executable(plant_oracle_dump plant_oracle_dump.cpp)
target_compile_options(plant_oracle_dump PRIVATE ${BCISIM_WARNINGS})
target_link_libraries(plant_oracle_dump PRIVATE bcisim_plant)
bcisim_oracle(oracle_plant test_plant_oracle.py plant_oracle_dump)
