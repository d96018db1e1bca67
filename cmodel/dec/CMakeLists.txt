# famc_dec: the golden decoder. Fixed point only: built with -mgeneral-regs-only (GCC, x86-64), so a
# floating-point operation anywhere in it is a compile error.
add_library(famc_dec STATIC
  decoder.cpp
  stream_header.cpp
  section_framer.cpp
  imesh_section.cpp
  imesh_section_v2.cpp
  skinning_section.cpp
  segment_decoder.cpp
  segment_header.cpp
  coder2_row_source.cpp
  dct_row.cpp
  coder1_row_source.cpp
  nary_row_source.cpp
  row_transform.cpp
)
target_link_libraries(famc_dec PUBLIC famc_common)
target_compile_options(famc_dec PRIVATE ${FAMC_NO_FLOAT_FLAGS})
