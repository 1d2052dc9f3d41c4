# Build-time step: wraps a .glsl file into a C++ source defining one const char* (raw string).
#   cmake -DIN=file.glsl -DOUT=file.cpp -DNAME=symbol -P embed_glsl.cmake
file(READ "${IN}" text)
file(WRITE "${OUT}.tmp"
  "// Generated from ${IN} by embed_glsl.cmake; do not edit.\n"
  "namespace hfc::glsl {\nextern const char* const ${NAME};\n"
  "const char* const ${NAME} = R\"HFGLSL(${text})HFGLSL\";\n}\n")
file(COPY_FILE "${OUT}.tmp" "${OUT}" ONLY_IF_DIFFERENT)
file(REMOVE "${OUT}.tmp")
