bcisim_test(ml_tests
  SOURCES test_classifiers.cpp test_one_vs_rest.cpp test_pso.cpp test_statistics.cpp test_data_split.cpp test_spd_geometry.cpp
  LIBS bcisim_ml)
