# ---- Riemannian geometry (models/ml/spd_geometry) and decoders (MDM, tangent space + LR) -------
# Against scipy.linalg (logm, sqrtm, eigvalsh), numpy and sklearn's LogisticRegression(liblinear).
add_executable(riemannian_oracle_dump riemannian_oracle_dump.cpp)
target_compile_options(riemannian_oracle_dump PRIVATE ${BCISIM_WARNINGS})
target_link_libraries(riemannian_oracle_dump PRIVATE bcisim_decoders bcisim_ml bcisim_kernel)
bcisim_oracle(oracle_riemannian test_riemannian_oracle.py riemannian_oracle_dump)
