# libFuzzer targets (clang only): configure with -DHANGARPLAN_FUZZ=ON, which also instruments all the
# project's code for coverage and runs it under AddressSanitizer and UndefinedBehaviorSanitizer. The
# parsers are fuzzed in memory; the mesh import reads a file (assimp is read in a child process).
foreach(target fuzz_scenario fuzz_heights fuzz_mesh_import fuzz_plan_reader fuzz_cityjson fuzz_tile_manifest)
  add_executable(${target} ${target}.cpp)
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
  target_link_libraries(${target} PRIVATE hp_data)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
