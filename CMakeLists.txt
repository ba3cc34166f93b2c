cmake_minimum_required(VERSION 3.22)
project(twoscale LANGUAGES C CXX VERSION 0.1.0)

# Release unless asked otherwise: the solver and the reader are only worth measuring optimised.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(TWOSCALE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(TWOSCALE_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
option(TWOSCALE_BENCHMARKS "Build the benchmarks" ON)

add_compile_options(-Wall -Wextra)
if(TWOSCALE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_SOURCE_DIR}/cmake)
include(Dependencies)
include(ProjectVersion)
include(GNUInstallDirs)

enable_testing()

add_subdirectory(installation)
add_subdirectory(process)
add_subdirectory(keyword)
add_subdirectory(database)
add_subdirectory(jointgen)
add_subdirectory(solver)
add_subdirectory(batch)
add_subdirectory(tests)
add_subdirectory(examples)

include(Packaging)
