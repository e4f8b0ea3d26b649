# The reference scenes built in C++ (each the twin of a hand-written .pov file
# in reference/scenes/ that real POV-Ray 3.7 renders), plus their registry.
file(GLOB scene_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/scenes/*.cpp)
add_library(lucent_reference_scenes STATIC ${scene_sources})
target_link_libraries(lucent_reference_scenes PUBLIC lucent_render)
