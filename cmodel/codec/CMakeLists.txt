# famc_codec: whole-stream helpers above the golden decoder: decode a stream into an animation in the
# user's vertex order (grid and float positions), decode its segments on several threads, walk a
# stream's sections without decoding them, and read a stream from a file. Floating point is allowed
# here: this is not part of the golden decoder, whose output it only maps (the grid-to-float mapping
# the stream header carries).
find_package(Threads REQUIRED)
add_library(famc_codec STATIC
  codec.cpp
  file_byte_source.cpp
  output_files.cpp
  parallel_decode.cpp
)
target_include_directories(famc_codec PUBLIC ${PROJECT_SOURCE_DIR}/cmodel)
target_link_libraries(famc_codec PUBLIC famc_dec famc_io Threads::Threads)
