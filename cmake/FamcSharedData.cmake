# The real sequences used by the tests and the benchmarks: the shared ones (../shared/data) and the
# bundled excerpt (data/chicken-excerpt), unpacked into the build tree at configure time.

# famc_unpack_archive(ARCHIVE DEST): unpack the .tar.xz ARCHIVE into DEST and mark it DEST/.unpacked.
function(famc_unpack_archive archive dest)
  file(MAKE_DIRECTORY "${dest}")
  execute_process(COMMAND ${CMAKE_COMMAND} -E tar xJf "${archive}" WORKING_DIRECTORY "${dest}" RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "famc: could not unpack ${archive}")
  endif()
  file(TOUCH "${dest}/.unpacked")
endfunction()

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
    famc_unpack_archive("${archive}" "${dest}")
  endif()
  set(${outvar} "${dest}" PARENT_SCOPE)
endfunction()

# famc_unpack_excerpt(OUTVAR): unpack the bundled excerpt data/chicken-excerpt (33 frames of chicken)
# into the build tree, again whenever the archive changes; OUTVAR is its frame folder.
function(famc_unpack_excerpt outvar)
  set(archive "${PROJECT_SOURCE_DIR}/data/chicken-excerpt/chicken_1-33.tar.xz")
  set(dest "${CMAKE_BINARY_DIR}/data/chicken-excerpt")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${archive}")
  if("${archive}" IS_NEWER_THAN "${dest}/.unpacked")
    file(REMOVE_RECURSE "${dest}")
    famc_unpack_archive("${archive}" "${dest}")
  endif()
  set(${outvar} "${dest}/chicken" PARENT_SCOPE)
endfunction()
