# libFuzzer targets (clang only): configure with -DHANGARPLAN_FUZZ=ON, which also instruments all the
# project's code for coverage and runs it under AddressSanitizer and UndefinedBehaviorSanitizer.
foreach(target fuzz_scenario fuzz_heights fuzz_mesh_import fuzz_plan_reader)
  add_executable(${target} ${target}.cpp)
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
  target_link_libraries(${target} PRIVATE hp_commands)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
