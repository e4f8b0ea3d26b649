# Importers: scene formats read into the neutral SceneDesc. lucent_pov is the
# POV-Ray 3.7 SDL importer.
file(GLOB pov_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/pov/*.cpp)
add_library(lucent_pov STATIC ${pov_sources})
target_include_directories(lucent_pov PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lucent_pov PUBLIC lucent_render)
