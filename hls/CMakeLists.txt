# The famc HLS model (hls/README.md): the decoder as synthesizable-subset C++ (header-only processes),
# run as a plain C++ cycle model and as a SystemC model. Built only when SystemC is found (the default
# datatype build uses sc_dt::sc_int/sc_uint).
#
#   famc_hls        plain C++ model, SystemC datatypes (bit-accurate widths)
#   famc_hls_fast   plain C++ model, <cstdint> types (-DFAMC_HLS_STDINT), for speed
#   famc_hls_run    CLI over famc_hls: decode a stream, print counters, write a dump
#   famc_hls_sc     the SystemC model (SC_MODULE per process, SC_CTHREAD, sc_fifo) and its sc_main testbench
if(TARGET SystemC::systemc)
  set(FAMC_SYSTEMC_TARGET SystemC::systemc)
else()
  set(FAMC_SYSTEMC_TARGET PkgConfig::SYSTEMC)
endif()
find_package(Threads REQUIRED)

# The bit-accurate types narrow by design (a W-bit register takes the low W bits), labels name every loop
# for the HLS reports, and the HLS pragmas are unknown to the compiler.
set(FAMC_HLS_WARNINGS -Wno-conversion -Wno-unknown-pragmas -Wno-unused-label)

set(FAMC_HLS_SOURCES famc_hls_support.cpp famc_hls_decoder.cpp tb/famc_hls_output.cpp tb/famc_hls_stage_dump.cpp)

# The testbench sources take the md5 of the output from cmodel/vectors/md5.h (header only).
add_library(famc_hls STATIC ${FAMC_HLS_SOURCES})
target_include_directories(famc_hls PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/tb
                                    PRIVATE ${PROJECT_SOURCE_DIR}/cmodel)
target_link_libraries(famc_hls PUBLIC ${FAMC_SYSTEMC_TARGET} Threads::Threads)
target_compile_options(famc_hls PUBLIC ${FAMC_HLS_WARNINGS})

add_library(famc_hls_fast STATIC ${FAMC_HLS_SOURCES})
target_include_directories(famc_hls_fast PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/tb
                                         PRIVATE ${PROJECT_SOURCE_DIR}/cmodel)
target_compile_definitions(famc_hls_fast PUBLIC FAMC_HLS_STDINT)
target_compile_options(famc_hls_fast PUBLIC ${FAMC_HLS_WARNINGS})
# No floating point in the model: the <cstdint> build of the processes (famc_hls_decoder.cpp
# instantiates all of them) is compiled with the C model's no-float flags (-mgeneral-regs-only on
# GCC/x86-64), so a floating-point operation there does not compile.
target_compile_options(famc_hls_fast PRIVATE ${FAMC_NO_FLOAT_FLAGS})

add_executable(famc_hls_run tb/famc_hls_run.cpp)
target_link_libraries(famc_hls_run PRIVATE famc_hls)

add_executable(famc_hls_sc sc/famc_hls_sc_main.cpp famc_hls_support.cpp tb/famc_hls_output.cpp tb/famc_hls_stage_dump.cpp
                           famc_hls_decoder.cpp)
target_include_directories(famc_hls_sc PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/tb
                                               ${CMAKE_CURRENT_SOURCE_DIR}/sc ${PROJECT_SOURCE_DIR}/cmodel)
target_compile_definitions(famc_hls_sc PRIVATE FAMC_HLS_SYSTEMC_MODEL)
target_compile_options(famc_hls_sc PRIVATE ${FAMC_HLS_WARNINGS})
target_link_libraries(famc_hls_sc PRIVATE ${FAMC_SYSTEMC_TARGET} Threads::Threads)
