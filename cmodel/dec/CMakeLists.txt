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
  recon_kernel_c.cpp
)
target_link_libraries(famc_dec PUBLIC famc_common famc_dec_fast)
target_compile_options(famc_dec PRIVATE ${FAMC_NO_FLOAT_FLAGS})

# famc_dec_fast: the fast reconstruction kernels (dec/recon_kernel.h), integer arithmetic in the vector
# registers, so built without famc_dec's flags; checked against the reference kernels by
# tests/codec/test_recon_kernels.cpp.
add_library(famc_dec_fast STATIC recon_kernel_fast.cpp)
target_link_libraries(famc_dec_fast PUBLIC famc_common)
