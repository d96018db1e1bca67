# famc_io: reading and writing animated meshes (OBJ/OFF frame folders, PC2 point caches, glTF morph
# target and skeletal animations), atomic outputs, and the distortion/rate metrics. Floating point, so it is not part of the
# fixed-point decoder.
add_library(famc_io STATIC
  file_output.cpp
  mesh_io.cpp
  metrics.cpp
  gltf_accessor.cpp
  gltf_animation.cpp
  gltf_reader.cpp
)
target_include_directories(famc_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_features(famc_io PUBLIC cxx_std_17)

# glTF input needs tinygltf (Debian package libtinygltf-dev); without it famc builds and runs, and
# reading a .gltf/.glb file fails with a message saying what to install.
find_package(TinyGLTF CONFIG QUIET)
if(TinyGLTF_FOUND AND TARGET TinyGLTF::TinyGLTF)
  target_link_libraries(famc_io PRIVATE TinyGLTF::TinyGLTF)
  target_compile_definitions(famc_io PRIVATE FAMC_HAVE_TINYGLTF=1)
  set(FAMC_HAVE_TINYGLTF ON CACHE INTERNAL "famc reads glTF input")
else()
  message(STATUS "famc: tinygltf not found (install the Debian package 'libtinygltf-dev'); glTF input is disabled")
  target_compile_definitions(famc_io PRIVATE FAMC_HAVE_TINYGLTF=0)
  set(FAMC_HAVE_TINYGLTF OFF CACHE INTERNAL "famc reads glTF input")
endif()
