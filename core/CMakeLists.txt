# Lucent core: one library per layer, so the include graph shows the layering
# (base/math <- geometry <- accel; image; materials, lights, scene, render on top).
# Sources are globbed per folder so each folder stays self-contained.

function(lucent_layer name)
  cmake_parse_arguments(L "" "" "DIRS;DEPS;PRIVATE_DEPS" ${ARGN})
  set(srcs)
  foreach(d ${L_DIRS})
    file(GLOB s CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${d}/*.cpp)
    list(APPEND srcs ${s})
  endforeach()
  if(srcs)
    add_library(${name} STATIC ${srcs})
    target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
    target_link_libraries(${name} PUBLIC ${L_DEPS} PRIVATE ${L_PRIVATE_DEPS})
  else()  # a layer still being written: headers only
    add_library(${name} INTERFACE)
    target_include_directories(${name} INTERFACE ${PROJECT_SOURCE_DIR})
    target_link_libraries(${name} INTERFACE ${L_DEPS})
  endif()
endfunction()

# The layers, lowest first; each names only the layers right below it that it
# uses (tests/layers/check_include_arrows.py checks every #include against
# this order, so an arrow the wrong way fails a test, not only a link).
lucent_layer(lucent_math DIRS base math DEPS glm::glm)
# Plain descriptions: what importers write and the builder reads.
lucent_layer(lucent_desc DIRS desc DEPS lucent_math)
# Triangle meshes and the builders shapes tessellate themselves with.
lucent_layer(lucent_mesh DIRS mesh DEPS lucent_math)
# One module per analytic shape (kernel, checks, construction, tessellation).
lucent_layer(lucent_geometry DIRS geometry DEPS lucent_desc lucent_mesh)
# lucent_image reads PNG with libpng and every other format through the
# OpenImageIO plugin (plugins/, dlopened on first use): nothing here links
# OpenImageIO, so no Lucent process loads its ~260 libraries at start-up.
find_package(PNG REQUIRED)
lucent_layer(lucent_image DIRS image DEPS lucent_math PRIVATE_DEPS PNG::PNG ${CMAKE_DL_LIBS})
add_dependencies(lucent_image lucent_oiio)  # whatever links it can find the plugin in build/lib
lucent_layer(lucent_sampling DIRS sampling DEPS lucent_math)
lucent_layer(lucent_accel DIRS accel DEPS lucent_geometry PRIVATE_DEPS embree)
lucent_layer(lucent_bsdf DIRS bsdf DEPS lucent_math)
lucent_layer(lucent_materials DIRS materials DEPS lucent_desc lucent_image)
lucent_layer(lucent_lights DIRS lights DEPS lucent_desc lucent_sampling lucent_bsdf)
# The builder and the render-ready Scene with its query interface.
lucent_layer(lucent_scene DIRS scene DEPS lucent_accel lucent_materials lucent_lights)
# Scenes as triangle meshes with PBR materials, for hosts and the glTF writer.
lucent_layer(lucent_export DIRS export DEPS lucent_scene)
lucent_layer(lucent_render DIRS render DEPS lucent_scene lucent_sampling lucent_bsdf TBB::tbb)
