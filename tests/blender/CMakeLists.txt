# The headless-Blender tests (label blender; exit 77 = skipped without Blender).
find_program(BLENDER_EXECUTABLE blender)
if(NOT BLENDER_EXECUTABLE)
  message(STATUS "blender not found: the blender tests will skip")
  set(BLENDER_EXECUTABLE blender)
endif()

# The addon's own smoke test: install build/lucent-blender.zip into a fresh
# user-scripts folder, render the default cube with LUCENT, check pixels.
add_test(NAME blender.addon_smoke
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_addon_smoke.py
                 --blender ${BLENDER_EXECUTABLE} --zip ${PROJECT_BINARY_DIR}/lucent-blender.zip)
set_tests_properties(blender.addon_smoke PROPERTIES LABELS blender SKIP_RETURN_CODE 77 TIMEOUT 300)

# The viewport session headless (sync, camera-only restarts, incremental re-sync).
add_test(NAME blender.addon_viewport
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_addon_viewport.py
                 --blender ${BLENDER_EXECUTABLE} --library $<TARGET_FILE:lucent_capi>)
set_tests_properties(blender.addon_viewport PROPERTIES LABELS blender SKIP_RETURN_CODE 77 TIMEOUT 300)
