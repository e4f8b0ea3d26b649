# The `lucent` command line: a small library (lucent_cli: the subcommands,
# option, switch and INI parsing, the built-in scene catalogue) and main.cpp.
# The tests link the library to test the parsing directly; reference/ links it
# into `lucent-ref`, which adds the reference scenes to the catalogue.
add_library(lucent_demo_scene STATIC ${CMAKE_CURRENT_SOURCE_DIR}/demo_scene.cpp)
target_include_directories(lucent_demo_scene PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lucent_demo_scene PUBLIC lucent_desc)

file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM cli_sources ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp ${CMAKE_CURRENT_SOURCE_DIR}/demo_scene.cpp)
add_library(lucent_cli STATIC ${cli_sources})
target_include_directories(lucent_cli PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lucent_cli PUBLIC lucent_render lucent_importers lucent_demo_scene
                      PRIVATE nlohmann_json::nlohmann_json)
# `lucent bench` runs reference/bench/bench.py from this source tree.
target_compile_definitions(lucent_cli PRIVATE LUCENT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(lucent ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
target_link_libraries(lucent PRIVATE lucent_cli)
