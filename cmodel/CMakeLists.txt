# The C model: the shared coding-tool library (famc_common, fixed point, used by encoder and decoder),
# the golden decoder (famc_dec, fixed point), the software encoder (famc_enc), mesh I/O and metrics
# (famc_io) and the command-line tool.
add_subdirectory(common)
foreach(dir io enc dec codec vectors cycles mpeg cli)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
