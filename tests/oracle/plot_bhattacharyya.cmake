# ---- plots: scripts/plot.py bhattacharyya-run (Fig. 5) and bhattacharyya-planner (Table 4) ----
# Not an oracle comparison: it runs bcisim on scenarios/bhattacharyya_online_oracle.yaml (one
# subject, two runs) and scenarios/bhattacharyya_planner.yaml (three via-points, two runs), checks
# that each figure is drawn from that run's files, and that bad run directories are refused.
add_test(NAME plot_bhattacharyya
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_plot_bhattacharyya.py
                 ${PROJECT_SOURCE_DIR}/scripts/plot.py $<TARGET_FILE:bcisim> ${PROJECT_SOURCE_DIR}/scenarios
                 ${CMAKE_CURRENT_BINARY_DIR}/plot_bhattacharyya)
