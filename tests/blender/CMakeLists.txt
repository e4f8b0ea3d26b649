# The headless-Blender tests (label `blender`): each runs one script of this
# folder inside `blender -b --factory-startup` through run.py, which gives it
# a fresh user-scripts folder, installs nothing itself, and exits 77 (skip)
# when Blender is not installed. The scripts install ${PROJECT_BINARY_DIR}/
# lucent-blender.zip (`make addon`) with bpy.ops.preferences.addon_install.
find_program(BLENDER_EXECUTABLE blender)
if(NOT BLENDER_EXECUTABLE)
  message(STATUS "blender not found: the blender tests will skip")
  set(BLENDER_EXECUTABLE blender)
endif()
set(lucent_blender_zip ${PROJECT_BINARY_DIR}/lucent-blender.zip)
set(lucent_blender_out ${CMAKE_CURRENT_BINARY_DIR}/out)

# lucent_blender_test(NAME SCRIPT [TIMEOUT seconds] [ARGS script arguments...])
function(lucent_blender_test name script)
  cmake_parse_arguments(T "" "TIMEOUT" "ARGS" ${ARGN})
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 300)
  endif()
  add_test(NAME blender.${name}
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run.py
                   --blender ${BLENDER_EXECUTABLE} --timeout ${T_TIMEOUT}
                   ${CMAKE_CURRENT_SOURCE_DIR}/${script} --
                   --zip ${lucent_blender_zip} --lucent $<TARGET_FILE:lucent>
                   --out ${lucent_blender_out}/${name} ${T_ARGS})
  set_tests_properties(blender.${name} PROPERTIES LABELS blender SKIP_RETURN_CODE 77
                       TIMEOUT ${T_TIMEOUT})
endfunction()

# Lucent's path tracer against Cycles, one test per scene of scenes.py.
foreach(scene cornell spheres textured light_point light_sun light_spot light_area_square
              light_area_rectangle light_area_disk light_area_ellipse instances subdivided)
  lucent_blender_test(cycles.${scene} test_cycles_compare.py ARGS ${scene})
endforeach()

# Lucent's Whitted integrator against Blender's render_povray export rendered
# by POV-Ray (skips without povray).
find_program(POVRAY_FOR_BLENDER povray)
if(POVRAY_FOR_BLENDER)
  set(povray_arg --povray ${POVRAY_FOR_BLENDER})
else()
  set(povray_arg --povray povray-not-found)
endif()
foreach(scene pov_diffuse pov_ortho)
  lucent_blender_test(povray.${scene} test_povray_compare.py ARGS ${povray_arg} ${scene})
endforeach()

# Robustness.
lucent_blender_test(cancel test_cancel.py)
# A latency test: not beside another 2-thread render on a 2-core machine
# (measured: 2 ms alone, up to 127 ms next to another blender test at -j2).
set_tests_properties(blender.cancel PROPERTIES RUN_SERIAL TRUE)
lucent_blender_test(memory test_memory.py)
# 20 viewport sessions through the engine's lifecycle (and 20 closed directly,
# 20 freed while rendering): the library's live scenes return to zero.
lucent_blender_test(viewport_sessions test_viewport_sessions.py)
# The addon's modules import each other without a cycle (parsed, no Blender needed).
add_test(NAME blender.addon_imports
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_addon_imports.py
                 ${PROJECT_SOURCE_DIR}/blender_addon/lucent)
set_tests_properties(blender.addon_imports PROPERTIES LABELS blender TIMEOUT 60)
lucent_blender_test(library_missing test_library_errors.py ARGS missing)
lucent_blender_test(library_broken test_library_errors.py ARGS broken)
lucent_blender_test(bad_material test_bad_material.py)
# Hostile scenes (bad textures, degenerate meshes, NaN, an empty scene, broken
# node links, degenerate cameras) all in ONE Blender: it must exit 0 and every
# case must print its result line (the script runs Blender through run.py
# itself and checks both).
add_test(NAME blender.addon_hostile
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_addon_hostile.py
                 --blender ${BLENDER_EXECUTABLE} --zip ${lucent_blender_zip}
                 --out ${lucent_blender_out}/addon_hostile --timeout 240)
set_tests_properties(blender.addon_hostile PROPERTIES LABELS blender SKIP_RETURN_CODE 77
                     TIMEOUT 300)
lucent_blender_test(export_speed test_export_speed.py)
lucent_blender_test(animation test_animation.py)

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
# Its restart and cancel latencies are timed: not beside another render on 2 cores.
set_tests_properties(blender.addon_viewport PROPERTIES LABELS blender SKIP_RETURN_CODE 77 TIMEOUT 300
                     RUN_SERIAL TRUE)
