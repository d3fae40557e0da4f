# Oracle tests: a small C++ program dumps bcisim results as JSON and /usr/bin/python3 compares
# them with numpy/scipy (independent implementations). The scripts FAIL (never skip) when numpy
# or scipy is missing. To add an oracle: add_executable + bcisim_oracle(name script target).
function(bcisim_oracle name script dump_target)
  add_test(NAME ${name}
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/${script}
                   $<TARGET_FILE:${dump_target}>)
endfunction()

# One file per topic (plant.cmake, dsp.cmake, ml.cmake, edf.cmake, ...), so that each module's
# oracles are declared next to each other and adding a topic touches no shared file.
file(GLOB BCISIM_ORACLE_TOPICS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
foreach(topic IN LISTS BCISIM_ORACLE_TOPICS)
  include(${topic})
endforeach()
