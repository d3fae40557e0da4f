# The regression library (engine/run/regression) without processes: patterns, leaves, tolerance
# files, comparisons with significance, the baseline store, the reports.
bcisim_test(regression_tests
  SOURCES path_pattern_test.cpp metric_leaves_test.cpp tolerances_test.cpp comparison_test.cpp baseline_store_test.cpp reports_test.cpp
  LIBS bcisim_regression)
