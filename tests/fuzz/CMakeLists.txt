# The libFuzzer targets (fuzz_sdl, fuzz_gltf, fuzz_capi).
# With LUCENT_FUZZ (clang; `make fuzz`): real fuzzers, -fsanitize=fuzzer.
# Otherwise (the normal g++ build): the same targets with replay_main.cpp, a
# program that runs the files it is given, and one CTest per target that
# replays tests/fuzz/regressions/<target>/ (every finding kept) and the
# hand-made seeds in tests/fuzz/seeds/<target>/.
set(fuzz_targets fuzz_sdl fuzz_gltf fuzz_capi)

if(LUCENT_FUZZ)
  # The C ABI compiled into the fuzzer itself: the shared library links with
  # --no-undefined, which the sanitizer runtimes (linked into executables
  # only) cannot satisfy.
  file(GLOB capi_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/capi/*.cpp)
  add_library(lucent_capi_fuzz STATIC ${capi_sources})
  target_include_directories(lucent_capi_fuzz PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(lucent_capi_fuzz PUBLIC lucent_render lucent_export lucent_importers)
  foreach(t ${fuzz_targets})
    add_executable(${t} ${t}.cpp)
    target_link_options(${t} PRIVATE -fsanitize=fuzzer)
  endforeach()
  target_link_libraries(fuzz_capi PRIVATE lucent_capi_fuzz)
else()
  foreach(t ${fuzz_targets})
    add_executable(${t} ${t}.cpp replay_main.cpp)
    add_test(NAME fuzz.${t}.regressions
             COMMAND ${t} ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${t} ${CMAKE_CURRENT_SOURCE_DIR}/seeds/${t})
    set_tests_properties(fuzz.${t}.regressions PROPERTIES LABELS fuzz TIMEOUT 300)
  endforeach()
  # The C ABI target calls the shared library the Blender addon loads.
  target_link_libraries(fuzz_capi PRIVATE lucent_capi)
endif()
target_link_libraries(fuzz_sdl PRIVATE lucent_pov)
target_link_libraries(fuzz_gltf PRIVATE lucent_gltf lucent_scene)
target_include_directories(fuzz_sdl PRIVATE ${PROJECT_SOURCE_DIR})

# The fuzzing dictionary comes from the parser's keyword table: make_sdl_dict
# writes it, and this test fails when the committed tests/fuzz/sdl.dict is not
# its output (run `build/bin/make_sdl_dict tests/fuzz/sdl.dict` after the
# table changes).
if(NOT LUCENT_FUZZ)
  add_executable(make_sdl_dict make_sdl_dict.cpp)
  target_link_libraries(make_sdl_dict PRIVATE lucent_pov)
  add_test(NAME fuzz.sdl_dict_is_current
           COMMAND sh -c "\"$1\" \"$2\" >/dev/null && cmp \"$2\" \"$3\""
                   sh $<TARGET_FILE:make_sdl_dict> ${CMAKE_CURRENT_BINARY_DIR}/sdl.dict
                   ${CMAKE_CURRENT_SOURCE_DIR}/sdl.dict)
  set_tests_properties(fuzz.sdl_dict_is_current PROPERTIES LABELS fuzz TIMEOUT 60)
endif()
