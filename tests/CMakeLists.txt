# Tests: each tests/<folder> is one GoogleTest executable, test_<folder>, made
# of all its test_*.cpp files (named after what they test), linked against the
# layer it tests, and registered with CTest one test per TEST with the label
# <folder>. One executable per folder instead of one per file cuts the links
# (about 90 executables before, 14 now) and still runs every test in its own
# process under ctest.
include(GoogleTest)

function(lucent_test_folder folder)
  file(GLOB tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/test_*.cpp)
  set(name test_${folder})
  add_executable(${name} ${tests})
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    LUCENT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    LUCENT_BINARY_DIR="${PROJECT_BINARY_DIR}")
  # The stability tests write the figures that stability.report reads.
  set(extra)
  if(folder STREQUAL "stability")
    set(extra FIXTURES_SETUP stability_figures)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${folder} ${extra})
endfunction()

lucent_test_folder(math lucent_math)
lucent_test_folder(geometry lucent_geometry)
lucent_test_folder(image lucent_image)
lucent_test_folder(sampling lucent_sampling)
lucent_test_folder(bsdf lucent_bsdf)
lucent_test_folder(render lucent_render lucent_pov lucent_demo_scene)
lucent_test_folder(pov lucent_pov lucent_render lucent_reference_scenes)
lucent_test_folder(gltf lucent_gltf lucent_render nlohmann_json::nlohmann_json)
lucent_test_folder(stability lucent_pov lucent_gltf lucent_render nlohmann_json::nlohmann_json)
# The command line (apps/): its option, switch and INI parsing as a library,
# and the built `lucent` run as a user runs it.
lucent_test_folder(cli lucent_cli lucent_image)
add_dependencies(test_cli lucent lucent-ref)
# The stability report (reference/stability/make_report.py) after every
# stability test: the page must be written and list every case and test file.
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME stability.report
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/reference/stability/make_report.py --check
                 --figures ${PROJECT_BINARY_DIR}/stability/figures
                 --out ${PROJECT_BINARY_DIR}/reference/stability
                 --tests ${CMAKE_CURRENT_SOURCE_DIR}/stability)
set_tests_properties(stability.report PROPERTIES LABELS stability FIXTURES_REQUIRED stability_figures
                     TIMEOUT 60)

# Reference images: POV-Ray renders reference/scenes/*.pov first (the
# povray_refs fixture), then tests/reference/ renders each C++ twin and
# compares. Without povray the fixture is left out and those tests skip.
find_program(POVRAY_EXECUTABLE povray)
set(povray_fixture)
if(POVRAY_EXECUTABLE)
  add_test(NAME reference_povray_renders
           COMMAND ${CMAKE_COMMAND} -E env POVRAY=${POVRAY_EXECUTABLE}
                   ${PROJECT_SOURCE_DIR}/reference/render_povray.sh
                   ${CMAKE_BINARY_DIR}/reference/povray)
  set_tests_properties(reference_povray_renders PROPERTIES
                       FIXTURES_SETUP povray_refs LABELS reference TIMEOUT 600)
  set(povray_fixture FIXTURES_REQUIRED povray_refs)
else()
  message(STATUS "povray not found: the reference image tests will skip")
endif()
file(GLOB reference_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/reference/test_*.cpp)
foreach(src ${reference_tests})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE lucent_render lucent_reference_scenes
                        GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    LUCENT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    LUCENT_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS reference ${povray_fixture})
endforeach()

# The POV-Ray reference suite (reference/pov): one test per scene and mode,
# Lucent's render against the committed POV-Ray image (reference/pov/suite.py
# check). Sample scenes that are not installed skip (exit 77).
find_package(Python3 COMPONENTS Interpreter REQUIRED)
set(suite_py ${PROJECT_SOURCE_DIR}/reference/pov/suite.py)
file(GLOB suite_inputs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/reference/pov/scenes/*.pov
     ${PROJECT_SOURCE_DIR}/reference/pov/blender/*.pov ${PROJECT_SOURCE_DIR}/reference/scenes/*.pov)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
             ${suite_py} ${PROJECT_SOURCE_DIR}/reference/pov/examples.txt ${suite_inputs})
execute_process(COMMAND ${Python3_EXECUTABLE} ${suite_py} list --cases
                OUTPUT_VARIABLE suite_cases RESULT_VARIABLE suite_status)
if(NOT suite_status EQUAL 0)
  message(FATAL_ERROR "reference/pov/suite.py list failed")
endif()
string(REPLACE "\n" ";" suite_cases "${suite_cases}")
foreach(case ${suite_cases})
  if(case)
    add_test(NAME pov_suite.${case}
             COMMAND ${Python3_EXECUTABLE} ${suite_py} check ${case} --lucent $<TARGET_FILE:lucent>
                     --out ${CMAKE_BINARY_DIR}/reference/pov/check)
    set_tests_properties(pov_suite.${case} PROPERTIES LABELS pov_suite SKIP_RETURN_CODE 77
                         TIMEOUT 300)
  endif()
endforeach()

# The Cycles reference suite (reference/cycles): one test per glTF scene,
# Lucent's path tracer against the committed Cycles EXR (check.py check).
# Skips (exit 77) without a reference or before Lucent has a path tracer.
set(cycles_py ${PROJECT_SOURCE_DIR}/reference/cycles/check.py)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
             ${cycles_py} ${PROJECT_SOURCE_DIR}/reference/cycles/scenes.json)
execute_process(COMMAND ${Python3_EXECUTABLE} ${cycles_py} list
                OUTPUT_VARIABLE cycles_cases RESULT_VARIABLE cycles_status)
if(NOT cycles_status EQUAL 0)
  message(FATAL_ERROR "reference/cycles/check.py list failed")
endif()
string(REPLACE "\n" ";" cycles_cases "${cycles_cases}")
foreach(case ${cycles_cases})
  if(case)
    add_test(NAME cycles_suite.${case}
             COMMAND ${Python3_EXECUTABLE} ${cycles_py} check ${case} --lucent $<TARGET_FILE:lucent>
                     --out ${CMAKE_BINARY_DIR}/reference/cycles/check)
    set_tests_properties(cycles_suite.${case} PROPERTIES LABELS cycles_suite
                         SKIP_RETURN_CODE 77 TIMEOUT 300)
  endif()
endforeach()

# The C ABI: tests link liblucent.so itself; the header is compiled as strict
# C99; the library must export nothing but lucent_* symbols.
add_library(capi_header_c99 OBJECT capi/header_c99.c)
set_target_properties(capi_header_c99 PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_options(capi_header_c99 PRIVATE -Wall -Wextra -pedantic-errors)
target_include_directories(capi_header_c99 PRIVATE ${PROJECT_SOURCE_DIR})
file(GLOB capi_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/capi/test_capi*.cpp)
list(FILTER capi_tests EXCLUDE REGEX "test_capi_(export|leaks)\\.cpp$")  # own executables, below
add_executable(test_capi ${capi_tests} $<TARGET_OBJECTS:capi_header_c99>)
target_link_libraries(test_capi PRIVATE lucent_capi GTest::gtest GTest::gtest_main)
target_compile_definitions(test_capi PRIVATE LUCENT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           LUCENT_BINARY_DIR="${PROJECT_BINARY_DIR}")
gtest_discover_tests(test_capi DISCOVERY_TIMEOUT 60 PROPERTIES LABELS capi)
add_test(NAME capi.exports_only_lucent_symbols
         COMMAND sh -c "nm -D --defined-only \"$1\" | awk '{print $3}' | grep -v '^lucent_' | grep -v '^LUCENT_0$' | grep . && exit 1 || exit 0"
                 sh $<TARGET_FILE:lucent_capi>)
set_tests_properties(capi.exports_only_lucent_symbols PROPERTIES LABELS capi)
# The addon's ctypes structures (blender_addon/lucent/capi.py) against the
# header: every struct's fields, offsets and sizes as the C compiler lays them
# out (abi_layout.c, C99), the enums, the version and the functions.
add_executable(capi_abi_layout capi/abi_layout.c)
set_target_properties(capi_abi_layout PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_options(capi_abi_layout PRIVATE -Wall -Wextra -pedantic-errors)
target_include_directories(capi_abi_layout PRIVATE ${PROJECT_SOURCE_DIR})
add_test(NAME capi.ctypes_layout
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/capi/check_ctypes_layout.py
                 --layout $<TARGET_FILE:capi_abi_layout> --header ${PROJECT_SOURCE_DIR}/capi/include/lucent.h
                 --addon ${PROJECT_SOURCE_DIR}/blender_addon)
set_tests_properties(capi.ctypes_layout PROPERTIES LABELS capi TIMEOUT 60)

# The leak test (README "Sanitizers and leaks"): 1,000 scenes and 100 renders in
# one process, its own executable so that its resident set and a valgrind run
# see nothing else.
add_executable(test_capi_leaks capi/test_capi_leaks.cpp)
target_link_libraries(test_capi_leaks PRIVATE lucent_capi GTest::gtest GTest::gtest_main)
target_compile_definitions(test_capi_leaks PRIVATE LUCENT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           LUCENT_BINARY_DIR="${PROJECT_BINARY_DIR}")
gtest_discover_tests(test_capi_leaks DISCOVERY_TIMEOUT 60 PROPERTIES LABELS capi TIMEOUT 900)
# The same loop, 100 scenes and 10 renders, under valgrind memcheck on the
# normal build (not the sanitizer build: ASan and valgrind exclude each other):
# any definitely, indirectly or possibly lost block fails it. About 20 s here.
find_program(VALGRIND_EXECUTABLE valgrind)
if(VALGRIND_EXECUTABLE AND NOT LUCENT_SANITIZE)
  add_test(NAME capi.leaks_valgrind
           COMMAND ${CMAKE_COMMAND} -E env LUCENT_LEAK_SCENES=100 LUCENT_LEAK_RENDERS=10 LUCENT_LEAK_NO_OIIO=1
                   ${VALGRIND_EXECUTABLE} --leak-check=full --error-exitcode=1 --num-callers=30
                   --suppressions=${CMAKE_CURRENT_SOURCE_DIR}/sanitizers/valgrind.supp
                   $<TARGET_FILE:test_capi_leaks>)
  set_tests_properties(capi.leaks_valgrind PROPERTIES LABELS capi TIMEOUT 300)
endif()

# The export for host importers (capi/capi_export.cpp) tested over the core
# and the POV-Ray importer directly, so it builds apart from the rest of the
# library.
add_executable(test_capi_export capi/test_capi_export.cpp ${PROJECT_SOURCE_DIR}/capi/capi_export.cpp
               ${PROJECT_SOURCE_DIR}/capi/capi_snapshot.cpp)
target_link_libraries(test_capi_export PRIVATE lucent_importers lucent_export lucent_render GTest::gtest GTest::gtest_main)
target_compile_definitions(test_capi_export PRIVATE LUCENT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           LUCENT_BINARY_DIR="${PROJECT_BINARY_DIR}")
gtest_discover_tests(test_capi_export DISCOVERY_TIMEOUT 60 PROPERTIES LABELS capi)

# The addon's File > Import > POV-Ray operator (blender_addon/lucent/pov_import.py)
# in headless Blender, over the built library; the script starts Blender
# itself and exits 77 (skip) without it.
add_test(NAME blender.pov_import
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/blender/test_pov_import.py
                 --library $<TARGET_SONAME_FILE:lucent_capi> --source ${PROJECT_SOURCE_DIR})
set_tests_properties(blender.pov_import PROPERTIES LABELS blender SKIP_RETURN_CODE 77 TIMEOUT 300)
# The camera conversion's arithmetic, tested on its own (capi_camera.cpp).
add_executable(test_capi_camera_math capi/camera_math.cpp ${PROJECT_SOURCE_DIR}/capi/capi_camera.cpp)
target_link_libraries(test_capi_camera_math PRIVATE lucent_render lucent_pov GTest::gtest GTest::gtest_main)
target_include_directories(test_capi_camera_math PRIVATE ${PROJECT_SOURCE_DIR})
gtest_discover_tests(test_capi_camera_math DISCOVERY_TIMEOUT 60 PROPERTIES LABELS capi)

# The headless-Blender tests of the addon (label blender).
add_subdirectory(blender)

# The hostile-input corpus (label hostile).
add_subdirectory(hostile)

# `lucent bench` (reference/bench) and the mesh throughput harness (label bench).
add_subdirectory(bench)

# The fuzz targets as replay programs: every kept finding and seed runs once (label fuzz).
add_subdirectory(fuzz)

# The include arrows follow the layer order (tests/layers/check_include_arrows.py).
add_test(NAME layers.include_arrows
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/layers/check_include_arrows.py)
set_tests_properties(layers.include_arrows PROPERTIES LABELS layers TIMEOUT 60)
