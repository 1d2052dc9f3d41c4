# frep_image: PNG (OpenImageIO) and multi-layer EXR (OpenEXR) files for frep::Frame.
find_package(OpenEXR 3 REQUIRED)
find_package(OpenImageIO 2.4 REQUIRED)
find_package(PNG REQUIRED)
# Debian's OpenImageIO config names /usr/include/opencv4, which does not exist without
# libopencv-core-dev, and CMake then refuses to generate: drop that entry.
foreach(prop INTERFACE_INCLUDE_DIRECTORIES INTERFACE_SYSTEM_INCLUDE_DIRECTORIES)
  get_target_property(dirs OpenImageIO::OpenImageIO ${prop})
  if(dirs)
    list(FILTER dirs EXCLUDE REGEX "opencv4")
    set_target_properties(OpenImageIO::OpenImageIO PROPERTIES ${prop} "${dirs}")
  endif()
endforeach()

add_library(frep_image atomic_file.cpp decode_budget.cpp environment_loader.cpp exr_io.cpp oiio_pixels.cpp
  png_check.cpp png_io.cpp)
frep_headers(frep_image image)
target_link_libraries(frep_image PUBLIC frep_render PRIVATE OpenEXR::OpenEXR OpenImageIO::OpenImageIO
  PNG::PNG)
