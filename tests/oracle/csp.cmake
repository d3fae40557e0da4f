# ---- decoders: classical CSP (models/decoders/csp.hpp) vs mne.decoding.CSP ---------------------
add_executable(csp_oracle_dump csp_oracle_dump.cpp)
target_compile_options(csp_oracle_dump PRIVATE ${BCISIM_WARNINGS})
target_link_libraries(csp_oracle_dump PRIVATE bcisim_decoders)
bcisim_oracle(oracle_csp test_csp_oracle.py csp_oracle_dump)
