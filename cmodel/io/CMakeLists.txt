# famc_io: reading and writing animated meshes (OBJ/OFF frame folders, PC2 point caches) and the
# distortion/rate metrics. Floating point, so it is not part of the fixed-point decoder.
add_library(famc_io STATIC
  mesh_io.cpp
  metrics.cpp
)
target_include_directories(famc_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_features(famc_io PUBLIC cxx_std_17)
