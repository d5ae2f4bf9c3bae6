# Vectors for the Icarus Verilog cross-checks of the preprocessing module and the
# state predictor (tests/run_icarus.py, tb/icarus/*_tb.v): golden-model stimulus
# and expectations written to a text file that the Verilog benches read.
add_executable(specvla_icarus_vectors ${CMAKE_CURRENT_SOURCE_DIR}/icarus_vectors.cpp)
target_link_libraries(specvla_icarus_vectors PRIVATE specvla_tb_preproc specvla_tb_state_predictor CLI11::CLI11)
target_compile_options(specvla_icarus_vectors PRIVATE -Wall -Wextra)
