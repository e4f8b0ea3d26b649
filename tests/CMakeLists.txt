# Tests: every tests/<folder>/test_*.cpp is its own GoogleTest executable,
# linked against that folder's layer, and registered with CTest.
include(GoogleTest)

function(lucent_test_folder folder)
  file(GLOB tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/test_*.cpp)
  foreach(src ${tests})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main)
    target_compile_definitions(${name} PRIVATE
      LUCENT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
      LUCENT_BINARY_DIR="${PROJECT_BINARY_DIR}")
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${folder})
  endforeach()
endfunction()

lucent_test_folder(math lucent_math)
lucent_test_folder(geometry lucent_geometry)
lucent_test_folder(image lucent_image)
lucent_test_folder(sampling lucent_sampling)
lucent_test_folder(render lucent_render)
lucent_test_folder(reference lucent_render lucent_reference_scenes)
