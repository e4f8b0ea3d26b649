# The hostile-input corpus (label hostile): the command line over each format
# folder (run_cli.py, two inputs at a time), the manifest check, and every
# input through the C ABI in one process per folder (test_hostile_capi).
find_package(Python3 COMPONENTS Interpreter REQUIRED)
set(hostile_dir ${CMAKE_CURRENT_SOURCE_DIR})
foreach(part sdl gltf glb textures ini)
  add_test(NAME hostile.cli.${part}
           COMMAND ${Python3_EXECUTABLE} ${hostile_dir}/run_cli.py --lucent $<TARGET_FILE:lucent>
                   --prefix ${part} --jobs 2)
  set_tests_properties(hostile.cli.${part} PROPERTIES LABELS hostile TIMEOUT 300)
endforeach()
add_test(NAME hostile.manifest
         COMMAND ${Python3_EXECUTABLE} ${hostile_dir}/run_cli.py --lucent $<TARGET_FILE:lucent>
                 --check-manifest)
set_tests_properties(hostile.manifest PROPERTIES LABELS hostile TIMEOUT 120)

add_executable(test_hostile_capi test_hostile_capi.cpp)
target_link_libraries(test_hostile_capi PRIVATE lucent_capi nlohmann_json::nlohmann_json
                      GTest::gtest GTest::gtest_main)
target_compile_definitions(test_hostile_capi PRIVATE LUCENT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_hostile_capi DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS hostile TIMEOUT 300)
