# Tests: one sub-folder per area, each with its own CMakeLists.txt. Labels: unit, lang,
# golden, conformance, render.
find_package(GTest REQUIRED)
include(GoogleTest)
# Each test program is asked for its list of tests when ctest runs, not as a step of the
# build: a build on a busy machine then never fails on the listing's time limit.
set(CMAKE_GTEST_DISCOVER_TESTS_DISCOVERY_MODE PRE_TEST)
# The listing may take longer than gtest's default 5 s: a sanitizer build starts slowly,
# and more so on a busy machine. A call's own DISCOVERY_TIMEOUT, given after, still wins.
function(gtest_discover_tests target)
  _gtest_discover_tests(${target} DISCOVERY_TIMEOUT 120 ${ARGN})
endfunction()

# frep_add_isa_tests(<name> <target> FILTER <gtest filter> [LABELS ...] [ENVIRONMENT ...]):
# the filtered tests of <target> once more per instruction set the CPU renderer's kernels can
# be forced to (hfc/batch/simd_variant.cpp; a plain run takes the widest the CPU has), as the
# ctest entries <name>.avx2 and <name>.generic. The second runs after the first, so that the
# GL driver's shader cache spares it compiling the same shaders again. Where the CPU has no
# AVX-512 the plain run already takes AVX2, so only <name>.generic is added.
set(frep_forced_isas avx2 generic)
if(EXISTS /proc/cpuinfo)
  file(STRINGS /proc/cpuinfo frep_cpu_flags REGEX "^flags" LIMIT_COUNT 1)
  if(frep_cpu_flags AND NOT frep_cpu_flags MATCHES "[ \t]avx512f( |$)")
    set(frep_forced_isas generic)
  endif()
endif()
function(frep_add_isa_tests name target)
  cmake_parse_arguments(arg "" "FILTER" "LABELS;ENVIRONMENT" ${ARGN})
  foreach(isa ${frep_forced_isas})
    add_test(NAME ${name}.${isa} COMMAND ${target} --gtest_filter=${arg_FILTER})
    set_tests_properties(${name}.${isa} PROPERTIES
      ENVIRONMENT "FREP_BATCH_ISA=${isa};FREP_WALK_ISA=${isa};FREP_ANALYTIC_ISA=${isa};${arg_ENVIRONMENT}"
      LABELS "${arg_LABELS}"
      SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")
  endforeach()
  if(avx2 IN_LIST frep_forced_isas)
    set_tests_properties(${name}.generic PROPERTIES DEPENDS ${name}.avx2)
  endif()
endfunction()

# Test helpers are included as "tests/<area>/x.h"; everything else comes from the targets a
# test links.
frep_directory_headers(frep_tests tests)

# Every sub-folder is an area with its own CMakeLists.txt.
file(GLOB test_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(d ${test_dirs})
  if(IS_DIRECTORY ${d})
    add_subdirectory(${d})
  endif()
endforeach()
