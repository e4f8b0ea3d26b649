# The Blender addon zip: ${CMAKE_BINARY_DIR}/lucent-blender.zip holds
# lucent/*.py, lucent/liblucent.so.0 and lucent/liblucent_oiio.so, the
# OpenImageIO plugin liblucent dlopens for texture files other than PNG
# (scripts/make_addon_zip.py). In ALL,
# so a plain build (and ctest's blender tests) always has a current zip.
find_package(Python3 COMPONENTS Interpreter REQUIRED)
file(GLOB lucent_addon_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/lucent/*.py)
set(lucent_addon_zip ${CMAKE_BINARY_DIR}/lucent-blender.zip)
add_custom_command(
  OUTPUT ${lucent_addon_zip}
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/make_addon_zip.py
          --source ${CMAKE_CURRENT_SOURCE_DIR}/lucent
          --library $<TARGET_FILE:lucent_capi>
          --plugin $<TARGET_FILE:lucent_oiio>
          --out ${lucent_addon_zip}
  DEPENDS ${lucent_addon_sources} lucent_capi lucent_oiio ${PROJECT_SOURCE_DIR}/scripts/make_addon_zip.py
  COMMENT "Packing the Blender addon (lucent-blender.zip)"
  VERBATIM)
add_custom_target(addon ALL DEPENDS ${lucent_addon_zip})
