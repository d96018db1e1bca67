add_executable(famc famc.cpp cabac_roundtrip.cpp)
target_link_libraries(famc PRIVATE famc_common CLI11::CLI11)
target_include_directories(famc PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
