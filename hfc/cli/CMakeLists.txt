# The hfc command (build/bin/hfc) and hfc_conform, the conformance runner it and the tests use.
find_package(CLI11 CONFIG REQUIRED)

add_library(hfc_conform conformance.cpp)
frep_headers(hfc_conform hfc/cli/conformance.h)
target_link_libraries(hfc_conform PUBLIC hfc_lower hfc_eval)

add_executable(hfc main.cpp options.cpp)
frep_headers(hfc hfc/cli)
target_link_libraries(hfc PRIVATE hfc_conform hfc_lower hfc_eval hfc_glsl CLI11::CLI11)

# `hfc --version`: the project version and the commit the binary was built from
# (git_commit.h, re-stamped on every build).
add_dependencies(hfc frep_git_commit)
target_include_directories(hfc PRIVATE ${FREP_GIT_COMMIT_DIR})
set_source_files_properties(options.cpp PROPERTIES COMPILE_DEFINITIONS
  "HFC_VERSION=\"${PROJECT_VERSION}\"")
