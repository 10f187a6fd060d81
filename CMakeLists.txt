cmake_minimum_required(VERSION 3.22)
project(hangarplan VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

add_compile_options(-Wall -Wextra -Wpedantic)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # GCC 12 reports false -Wrestrict positives inside std::string concatenation (GCC bug 105329).
  add_compile_options(-Wno-restrict)
endif()

option(HANGARPLAN_BUILD_TESTS "Build the Catch2 test suite" ON)
option(HANGARPLAN_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(HANGARPLAN_FUZZ "Build the libFuzzer targets (clang; implies HANGARPLAN_SANITIZE)" OFF)

if(HANGARPLAN_SANITIZE OR HANGARPLAN_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(HANGARPLAN_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)

# Dependencies point one way: apps -> data -> planning -> geometry, charging beside geometry.
add_subdirectory(geometry)
add_subdirectory(charging)
add_subdirectory(planning)
add_subdirectory(data)
add_subdirectory(apps)

if(HANGARPLAN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(HANGARPLAN_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
