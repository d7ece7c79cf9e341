cmake_minimum_required(VERSION 3.25)
project(leash VERSION 0.1.0 DESCRIPTION "A robot controller that learns navigation tasks from a teacher's corrections" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(LEASH_WARNINGS_AS_ERRORS "Treat warnings in leash's own code as errors" ON)
option(LEASH_BUILD_TESTS "Build the test suite" ON)
option(LEASH_BUILD_FUZZERS "Build the libFuzzer targets (clang only; the fuzz preset sets it)" OFF)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)

# Warnings for leash's own targets only; third-party headers come in as SYSTEM includes.
add_library(leash_warnings INTERFACE)
target_compile_options(leash_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Woverloaded-virtual -Wcast-align
  -Wnull-dereference -Wimplicit-fallthrough -Wold-style-cast -Wfloat-conversion
  $<$<BOOL:${LEASH_WARNINGS_AS_ERRORS}>:-Werror>)

# Every target includes by path from the repository root: "firmware/model/contexts.hpp".
set(LEASH_SOURCE_ROOT ${CMAKE_CURRENT_SOURCE_DIR})

add_subdirectory(firmware)
add_subdirectory(hal)
add_subdirectory(sim)
add_subdirectory(host)

if(LEASH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(LEASH_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()
