# ---- xDAWN ERP decoder (models/decoders/xdawn_erp_decoder) vs scipy.linalg.eigh and sklearn ----
add_executable(xdawn_oracle_dump xdawn_oracle_dump.cpp)
target_compile_options(xdawn_oracle_dump PRIVATE ${BCISIM_WARNINGS})
target_link_libraries(xdawn_oracle_dump PRIVATE bcisim_decoders bcisim_kernel)
bcisim_oracle(oracle_xdawn test_xdawn_oracle.py xdawn_oracle_dump)
