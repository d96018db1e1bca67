# The shared real sequences (../shared/data), used by the tests and the benchmarks.
# famc_unpack_sequence(NAME OUTVAR): unpack ../shared/data/NAME/NAME.tar.xz into the build tree at
# configure time and return the folder in OUTVAR (empty when the shared data are absent).
set(FAMC_SHARED_DATA "${PROJECT_SOURCE_DIR}/../shared/data" CACHE PATH "Folder with the shared sequences")
function(famc_unpack_sequence name outvar)
  set(archive "${FAMC_SHARED_DATA}/${name}/${name}.tar.xz")
  set(dest "${CMAKE_BINARY_DIR}/data/${name}")
  if(NOT EXISTS "${archive}")
    set(${outvar} "" PARENT_SCOPE)
    return()
  endif()
  if(NOT EXISTS "${dest}/.unpacked")
    file(MAKE_DIRECTORY "${dest}")
    execute_process(COMMAND ${CMAKE_COMMAND} -E tar xJf "${archive}" WORKING_DIRECTORY "${dest}"
                    RESULT_VARIABLE rc)
    if(NOT rc EQUAL 0)
      message(FATAL_ERROR "famc: could not unpack ${archive}")
    endif()
    file(TOUCH "${dest}/.unpacked")
  endif()
  set(${outvar} "${dest}" PARENT_SCOPE)
endfunction()
