cmake_minimum_required(VERSION 3.25)
project(facestudy VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Perception research on facial animation: stimuli, 2AFC runner, analysis")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(FACESTUDY_BUILD_TESTS "Build the GoogleTest suites" ON)
option(FACESTUDY_BUILD_BENCH "Build the benchmarks in bench/" ON)
option(FACESTUDY_WERROR "Treat warnings in project code as errors (CI)" OFF)
option(FACESTUDY_SANITIZE "Build with AddressSanitizer + UBSan" OFF)
option(FACESTUDY_TSAN "Build with ThreadSanitizer" OFF)
option(FACESTUDY_FUZZ "Build the libFuzzer targets in tests/fuzz (needs clang)" OFF)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(FacestudyDependencies)
include(IncludeRoots)

# Warnings for project code only; applied per target through this interface library.
add_library(facestudy_warnings INTERFACE)
# -Wno-restrict: GCC 12 reports false overlaps in std::string's operator+ (GCC PR 105329).
# -Wmissing-declarations: no exported function without a declaration in a header (a
# helper of one file goes in its anonymous namespace).
target_compile_options(facestudy_warnings INTERFACE -Wall -Wextra -Wpedantic -Wmissing-declarations
                       $<$<CXX_COMPILER_ID:GNU>:-Wshadow=local -Wno-restrict>)
if(FACESTUDY_WERROR)
  target_compile_options(facestudy_warnings INTERFACE -Werror)
endif()
if(FACESTUDY_FUZZ)
  # Coverage instrumentation for the libraries the fuzz targets call.
  # Undefined behaviour stops the run (as a crash) instead of being logged and passed over.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=all)
endif()
if(FACESTUDY_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(FACESTUDY_TSAN)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()

configure_file(common/facestudy/common/version.h.in
               ${CMAKE_CURRENT_BINARY_DIR}/generated/facestudy/common/version.h @ONLY)

add_subdirectory(common)
add_subdirectory(media)
add_subdirectory(stimuli)
add_subdirectory(analysis)
add_subdirectory(runner)
add_subdirectory(cmd)

if(FACESTUDY_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(FACESTUDY_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(FACESTUDY_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
