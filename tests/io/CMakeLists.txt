# test_io: mesh readers/writers, atomic outputs (io/file_output.h) and metrics. The real-sequence tests read the shared cow and chicken
# sequences (skipped when ../shared/data is absent) and the bundled chicken excerpt.
famc_unpack_sequence(cow cow_dir)
famc_unpack_sequence(chicken chicken_dir)

famc_unpack_excerpt(excerpt_frames)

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
  SOURCES test_file_output.cpp test_mesh_io.cpp test_metrics.cpp
  LIBS famc_io
  LABELS io)
target_compile_definitions(test_io PRIVATE
  FAMC_COW_FRAMES="${cow_frames}"
  FAMC_COW_REST="${cow_rest}"
  FAMC_CHICKEN_FRAMES="${chicken_frames}"
  FAMC_CHICKEN_EXCERPT_FRAMES="${excerpt_frames}")

# test_gltf: glTF morph-target and skinned input (tiny glTF files written by the test; the three.js horse
# from ../shared/data/threejs-horse-morph when present; the RiggedFigure in data/rigged-figure). Its tests skip when famc is built without tinygltf.
famc_add_test(test_gltf SOURCES test_gltf.cpp LIBS famc_io nlohmann_json::nlohmann_json Eigen3::Eigen LABELS io)
target_compile_definitions(test_gltf PRIVATE FAMC_HORSE_GLB="${FAMC_SHARED_DATA}/threejs-horse-morph/Horse.glb"
                                            FAMC_RIGGED_FIGURE="${PROJECT_SOURCE_DIR}/data/rigged-figure/RiggedFigure.glb")
