# ---- ml: classifiers vs scikit-learn, kappa/Friedman/chi-square/t-test vs sklearn and scipy -----
add_executable(ml_oracle_dump ml_oracle_dump.cpp)
target_compile_options(ml_oracle_dump PRIVATE ${BCISIM_WARNINGS})
target_link_libraries(ml_oracle_dump PRIVATE bcisim_ml)
bcisim_oracle(oracle_ml test_ml_oracle.py ml_oracle_dump)
