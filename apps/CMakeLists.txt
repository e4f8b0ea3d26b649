# The `lucent` command line: thin front ends over the core.
file(GLOB app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(lucent ${app_sources})
target_link_libraries(lucent PRIVATE lucent_render lucent_pov lucent_gltf lucent_reference_scenes nlohmann_json::nlohmann_json)
# `lucent bench` runs reference/bench/bench.py from this source tree.
target_compile_definitions(lucent PRIVATE LUCENT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
