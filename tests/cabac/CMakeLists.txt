famc_add_test(test_cabac
  SOURCES test_engine.cpp test_tables.cpp test_binarization.cpp test_compression.cpp test_robustness.cpp
  LIBS famc_common
  LABELS cabac)
