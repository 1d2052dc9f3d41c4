# The hfc command (build/bin/hfc) and hfc_conform, the conformance runner it and the tests use.
find_package(CLI11 CONFIG REQUIRED)

add_library(hfc_conform conformance.cpp)
frep_headers(hfc_conform hfc/cli/conformance.h)
target_link_libraries(hfc_conform PUBLIC hfc_lower hfc_eval)

add_executable(hfc main.cpp options.cpp)
frep_headers(hfc hfc/cli)
target_link_libraries(hfc PRIVATE hfc_conform hfc_lower hfc_eval hfc_glsl CLI11::CLI11)

# `hfc --version`: the project version and the commit this build was configured at.
execute_process(COMMAND git rev-parse --short HEAD
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  OUTPUT_VARIABLE hfc_git_commit OUTPUT_STRIP_TRAILING_WHITESPACE
  RESULT_VARIABLE hfc_git_result ERROR_QUIET)
if(NOT hfc_git_result EQUAL 0 OR hfc_git_commit STREQUAL "")
  set(hfc_git_commit unknown)
endif()
set_source_files_properties(options.cpp PROPERTIES COMPILE_DEFINITIONS
  "HFC_VERSION=\"${PROJECT_VERSION}\";HFC_GIT_COMMIT=\"${hfc_git_commit}\"")
