# ---- plots: scripts/plot.py movement (Fig. 3 of Rakshit 2020) on a small fabricated run --------
# Not an oracle comparison: it checks that the figure is drawn from the trace.csv / events.jsonl
# contract, with /usr/bin/python3 and Debian's matplotlib as in the other Python tests.
add_test(NAME plot_movement
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_plot_movement.py
                 ${PROJECT_SOURCE_DIR}/scripts/plot.py ${CMAKE_CURRENT_BINARY_DIR}/plot_movement)

# ---- plots: scripts/plot.py root-locus (Fig. 4) on what `bcisim analyze root-locus --csv` writes --
add_test(NAME plot_root_locus
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_plot_root_locus.py
                 ${PROJECT_SOURCE_DIR}/scripts/plot.py $<TARGET_FILE:bcisim> ${CMAKE_CURRENT_BINARY_DIR}/plot_root_locus)
