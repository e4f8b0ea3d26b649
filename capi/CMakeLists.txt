# liblucent.so.N: the C ABI (include/lucent.h). Only lucent_* symbols are
# exported (hidden visibility plus a version script); the major version is in
# the soname.
add_library(lucent_capi SHARED lucent_capi.cpp capi_camera.cpp capi_materials.cpp capi_mesh.cpp capi_render.cpp
            capi_scene.cpp capi_snapshot.cpp capi_export.cpp)
set_target_properties(lucent_capi PROPERTIES
  OUTPUT_NAME lucent
  VERSION ${PROJECT_VERSION}
  SOVERSION 0
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
target_include_directories(lucent_capi PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lucent_capi PRIVATE lucent_render lucent_export lucent_importers
                      -Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/lucent.map -Wl,--no-undefined)
set_property(TARGET lucent_capi APPEND PROPERTY LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/lucent.map)
