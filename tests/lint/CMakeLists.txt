# Checks over the sources themselves (run by /usr/bin/python3, standard library only).
# Order-dependent calls (issue 10): no full expression may make two random draws (or other
# calls whose order matters), since C++ leaves their order unspecified and GCC and clang differ.
add_test(NAME lint_order_dependent_calls
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/order_dependent_calls.py
                 ${PROJECT_SOURCE_DIR} engine eeg_synth models tests)
# The checker itself: it must find every planted case of its fixture, and nothing else there.
add_test(NAME lint_order_dependent_calls_self_test
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/order_dependent_calls.py
                 --self-test ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/order_dependent_calls.cpp.txt
                 ${PROJECT_SOURCE_DIR} engine eeg_synth models)
