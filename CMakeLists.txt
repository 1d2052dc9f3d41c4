# frep: interactive ray shading of HyperFun (FRep) models.
# Modules, one folder each, in layer order: hfc (the compiler; no GL, no Embree), render (the
# scene and renderer interfaces), image (image files), gpu (OpenGL renderer), cpu (Embree
# renderer), viewer (the interactive window), app (the frep command), then tests and bench.
cmake_minimum_required(VERSION 3.25)
project(frep VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

add_compile_options(-Wall -Wextra -Wno-unused-parameter -Werror=switch)

# -DFREP_UNITY_BUILD=ON (what scripts/setup.sh builds): each target's sources are compiled in
# batches of 16 as one unit, so their common headers are parsed once a batch, which halves the
# time of a clean build. File-local names (anonymous namespaces, static functions) must then be
# unique within a target. Off, each source is a unit of its own: the better choice while
# editing, when one changed file recompiles alone.
option(FREP_UNITY_BUILD "compile each target's sources in batches (a faster clean build)" OFF)
set(CMAKE_UNITY_BUILD ${FREP_UNITY_BUILD})
set(CMAKE_UNITY_BUILD_BATCH_SIZE 16)

# -DFREP_SANITIZE=address,undefined: every target compiled and linked with those sanitizers
# (scripts/test.sh --sanitize). -DFREP_FUZZ=ON (clang only): the libFuzzer targets of
# tests/fuzz, with every library instrumented for coverage and ASan+UBSan unless
# FREP_SANITIZE says otherwise. docs/robustness.md.
set(FREP_SANITIZE "" CACHE STRING "sanitizers for every target, e.g. address,undefined")
option(FREP_FUZZ "build the libFuzzer targets of tests/fuzz (clang)" OFF)
if(FREP_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)
  if(NOT FREP_SANITIZE)
    set(FREP_SANITIZE address,undefined)
  endif()
endif()
if(FREP_SANITIZE)
  add_compile_options(-fsanitize=${FREP_SANITIZE} -fno-omit-frame-pointer
    -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${FREP_SANITIZE})
endif()

# Includes are rooted at the repository (#include "hfc/ir/ir.h"), but each target offers only
# its own headers (frep_headers), so a missing target_link_libraries is a build error.
include(cmake/frep_headers.cmake)

# Where the shared reference material lives (tests skip when it is absent).
set(FREP_SHARED_DIR "${CMAKE_SOURCE_DIR}/../shared" CACHE PATH "shared/ reference folder")

enable_testing()

# frep_git_commit: include/frep_git_commit/git_commit.h (FREP_GIT_COMMIT), re-stamped on every
# build (cmake/git_commit.cmake); the targets that print the commit depend on it.
set(FREP_GIT_COMMIT_DIR ${PROJECT_BINARY_DIR}/include/frep_git_commit)
add_custom_target(frep_git_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DOUTPUT=${FREP_GIT_COMMIT_DIR}/git_commit.h -P ${PROJECT_SOURCE_DIR}/cmake/git_commit.cmake
  BYPRODUCTS ${FREP_GIT_COMMIT_DIR}/git_commit.h
  COMMENT "Stamping the git commit")

add_subdirectory(hfc)
# In layer order: each folder uses only those before it.
foreach(mod render image gpu cpu viewer app tests bench)
  add_subdirectory(${mod})
endforeach()
