# test_io: mesh readers/writers and metrics. The real-sequence tests read the shared cow and chicken
# sequences (skipped when ../shared/data is absent) and the bundled chicken excerpt.
famc_unpack_sequence(cow cow_dir)
famc_unpack_sequence(chicken chicken_dir)

# The bundled excerpt is unpacked into this build folder, again whenever the archive changes.
set(excerpt_archive "${PROJECT_SOURCE_DIR}/data/chicken-excerpt/chicken_1-33.tar.xz")
set(excerpt_dir "${CMAKE_CURRENT_BINARY_DIR}/chicken-excerpt")
set(excerpt_frames "")
if(EXISTS "${excerpt_archive}")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${excerpt_archive}")
  if("${excerpt_archive}" IS_NEWER_THAN "${excerpt_dir}/.unpacked")
    file(REMOVE_RECURSE "${excerpt_dir}")
    file(MAKE_DIRECTORY "${excerpt_dir}")
    execute_process(COMMAND ${CMAKE_COMMAND} -E tar xJf "${excerpt_archive}"
                    WORKING_DIRECTORY "${excerpt_dir}" RESULT_VARIABLE rc)
    if(NOT rc EQUAL 0)
      message(FATAL_ERROR "famc: could not unpack ${excerpt_archive}")
    endif()
    file(TOUCH "${excerpt_dir}/.unpacked")
  endif()
  set(excerpt_frames "${excerpt_dir}/chicken")
endif()

# The folders of frame files inside the archives (empty when absent: the tests then skip).
set(cow_frames "")
set(cow_rest "")
if(cow_dir)
  set(cow_frames "${cow_dir}/pcow")
  set(cow_rest "${cow_dir}/pcow.obj")
endif()
set(chicken_frames "")
if(chicken_dir)
  set(chicken_frames "${chicken_dir}/chickenCrossing")
endif()

famc_add_test(test_io
  SOURCES test_mesh_io.cpp test_metrics.cpp
  LIBS famc_io
  LABELS io)
target_compile_definitions(test_io PRIVATE
  FAMC_COW_FRAMES="${cow_frames}"
  FAMC_COW_REST="${cow_rest}"
  FAMC_CHICKEN_FRAMES="${chicken_frames}"
  FAMC_CHICKEN_EXCERPT_FRAMES="${excerpt_frames}")
