# frep_headers(TARGET PATH...): the headers a target offers, and nothing else.
#
# Includes are rooted at the repository ("hfc/ir/ir.h"), but the repository root is on no
# target's include path: each target gets a folder of its own in the build tree that holds
# symbolic links to just the paths given here (its folders or single headers, relative to the
# repository root), as a PUBLIC include directory. A file can then include a header only
# through a target it links, so a dependency missing from target_link_libraries is a build
# error instead of a link that happens to work.
function(frep_headers target)
  set(stage ${PROJECT_BINARY_DIR}/include/${target})
  foreach(path ${ARGN})
    set(source ${PROJECT_SOURCE_DIR}/${path})
    if(NOT EXISTS ${source})
      message(FATAL_ERROR "frep_headers(${target}): ${path} does not exist")
    endif()
    get_filename_component(parent ${stage}/${path} DIRECTORY)
    file(MAKE_DIRECTORY ${parent})
    file(CREATE_LINK ${source} ${stage}/${path} SYMBOLIC)
  endforeach()
  get_target_property(type ${target} TYPE)
  if(type STREQUAL "INTERFACE_LIBRARY")
    target_include_directories(${target} INTERFACE ${stage})
  elseif(type STREQUAL "EXECUTABLE")
    target_include_directories(${target} PRIVATE ${stage})
  else()
    target_include_directories(${target} PUBLIC ${stage})
  endif()
endfunction()

# frep_directory_headers(NAME PATH...): the same links for every target of the calling
# folder and those below it (tests and benchmarks reach their own helpers this way; the
# project's headers still come only through the targets they link).
function(frep_directory_headers name)
  set(stage ${PROJECT_BINARY_DIR}/include/${name})
  foreach(path ${ARGN})
    get_filename_component(parent ${stage}/${path} DIRECTORY)
    file(MAKE_DIRECTORY ${parent})
    file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${path} ${stage}/${path} SYMBOLIC)
  endforeach()
  include_directories(${stage})
endfunction()
