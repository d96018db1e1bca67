# cmodel/common: the CABAC engine against a literal transcription of H.264's flowcharts, the tables, the
# binarizations, compression and robustness of the engine (label cabac), and the integer inverse DCT.
famc_add_test(test_cabac
  SOURCES test_engine.cpp test_tables.cpp test_binarization.cpp test_compression.cpp test_robustness.cpp
  LIBS famc_common
  LABELS cabac)
famc_add_test(test_idct SOURCES test_idct.cpp LIBS famc_common LABELS codec)
