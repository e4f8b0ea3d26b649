# liblucent_oiio.so: the OpenImageIO plugin (every image format but PNG). A
# MODULE library in build/lib, dlopened by core/image/oiio_plugin.cpp on first
# use, found next to the binary holding the loader or in ../lib from it.
add_library(lucent_oiio MODULE oiio/lucent_oiio.cpp)
set_target_properties(lucent_oiio PROPERTIES
  PREFIX "lib"
  OUTPUT_NAME lucent_oiio
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
target_include_directories(lucent_oiio PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(lucent_oiio PRIVATE OpenImageIO::OpenImageIO -Wl,--no-undefined)
