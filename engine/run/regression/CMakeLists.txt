# bcisim_regression: `bcisim regress` without the process handling (engine/cli starts the runs):
# the suite, baselines and their atomic update, tolerance rules, comparison with significance
# tests, and the reports (text, Markdown, JUnit XML, JSON).
bcisim_library(bcisim_regression
  metric_leaves.cpp
  path_pattern.cpp
  tolerances.cpp
  comparison.cpp
  reports.cpp
  suite.cpp
  baseline_store.cpp)
target_link_libraries(bcisim_regression PUBLIC bcisim_run bcisim_scenario bcisim_ml nlohmann_json::nlohmann_json)
