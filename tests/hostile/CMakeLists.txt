# The hostile-input corpus (label hostile): the command line over each format
# folder (run_cli.py, two inputs at a time), the manifest check, and every
# input through the C ABI in one process per folder (test_hostile_capi).
find_package(Python3 COMPONENTS Interpreter REQUIRED)
set(hostile_dir ${CMAKE_CURRENT_SOURCE_DIR})
# name:prefix,prefix...: the SDL loops, macros and huge counts (the slow ones)
# apart from the rest of the SDL inputs.
foreach(part sdl_limits:sdl/huge_counts,sdl/infinite_loop,sdl/recursive_macro
             sdl:sdl/binary,sdl/deep_nesting,sdl/non_utf8,sdl/recursive_include,sdl/syntax,sdl/truncated,sdl/wrong_types
             gltf:gltf glb:glb textures:textures ini:ini)
  string(REPLACE ":" ";" part "${part}")
  list(GET part 0 name)
  list(GET part 1 prefixes)
  string(REPLACE "," ";" prefixes "${prefixes}")
  set(args)
  foreach(p ${prefixes})
    list(APPEND args --prefix ${p})
  endforeach()
  add_test(NAME hostile.cli.${name}
           COMMAND ${Python3_EXECUTABLE} ${hostile_dir}/run_cli.py --lucent $<TARGET_FILE:lucent>
                   ${args} --jobs 2)
  set_tests_properties(hostile.cli.${name} PROPERTIES LABELS hostile TIMEOUT 900)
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
                     PROPERTIES LABELS hostile TIMEOUT 900)
