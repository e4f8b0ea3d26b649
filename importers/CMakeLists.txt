# Importers: scene formats read into the neutral SceneDesc. lucent_pov is the
# POV-Ray 3.7 SDL importer.
file(GLOB pov_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/pov/*.cpp)
add_library(lucent_pov STATIC ${pov_sources})
target_include_directories(lucent_pov PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lucent_pov PUBLIC lucent_scene)

# lucent_gltf is the glTF 2.0 importer. It links Debian's compiled
# libtinygltf (TinyGLTF::TinyGLTF, built with stb); images are not decoded by
# tinygltf: a loader callback keeps the encoded bytes and lucent_image decodes
# them (libpng, or the OpenImageIO plugin).
find_package(TinyGLTF REQUIRED)
file(GLOB gltf_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gltf/*.cpp)
add_library(lucent_gltf STATIC ${gltf_sources})
target_include_directories(lucent_gltf PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lucent_gltf PUBLIC lucent_desc lucent_image PRIVATE TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json)

# The importer registry (scene_loader.h): load_scene() picks the importer by
# file type, for the command line and the C ABI.
add_library(lucent_importers STATIC ${CMAKE_CURRENT_SOURCE_DIR}/scene_loader.cpp)
target_include_directories(lucent_importers PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lucent_importers PUBLIC lucent_pov lucent_gltf)
