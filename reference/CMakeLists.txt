# The reference scenes built in C++ (each the twin of a hand-written .pov file
# in reference/scenes/ that real POV-Ray 3.7 renders), plus their registry.
file(GLOB scene_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/scenes/*.cpp)
list(REMOVE_ITEM scene_sources ${CMAKE_CURRENT_SOURCE_DIR}/lucent_ref_main.cpp)
add_library(lucent_reference_scenes STATIC ${scene_sources})
target_link_libraries(lucent_reference_scenes PUBLIC lucent_desc lucent_demo_scene)

# `lucent-ref`: the command line plus the reference scenes (--builtin NAME),
# for the tests and the report tool; not installed, not in the addon.
add_executable(lucent-ref ${CMAKE_CURRENT_SOURCE_DIR}/lucent_ref_main.cpp)
target_link_libraries(lucent-ref PRIVATE lucent_cli lucent_reference_scenes)
