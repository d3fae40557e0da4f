# ---- dsp: elliptic SOS designs/filters, Yule-Walker AR + PSD, AAR, Hilbert, Welch vs scipy ------
add_executable(dsp_oracle_dump dsp_oracle_dump.cpp)
target_compile_options(dsp_oracle_dump PRIVATE ${BCISIM_WARNINGS})
target_link_libraries(dsp_oracle_dump PRIVATE bcisim_dsp)
bcisim_oracle(oracle_dsp test_dsp_oracle.py dsp_oracle_dump)
