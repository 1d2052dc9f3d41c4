# Tests: one sub-folder per area, each with its own CMakeLists.txt. Labels: unit, lang,
# golden, conformance, render.
find_package(GTest REQUIRED)
include(GoogleTest)
file(GLOB test_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(d ${test_dirs})
  if(IS_DIRECTORY ${d} AND EXISTS ${d}/CMakeLists.txt)
    add_subdirectory(${d})
  endif()
endforeach()
