# Lucent: a POV-Ray-compatible ray tracer on Embree. Top-level build.
cmake_minimum_required(VERSION 3.25)
project(lucent VERSION 0.1.0 LANGUAGES C CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  set(CMAKE_C_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

add_compile_options(-Wall -Wextra)
include(cmake/sanitizers.cmake)

find_package(embree 3.13 REQUIRED)
find_package(TBB REQUIRED)
find_package(OpenImageIO REQUIRED)
# Debian's OpenImageIO 2.4 config names /usr/include/opencv4 even when OpenCV is
# not installed, and CMake rejects imported targets with missing include dirs:
# keep only the folders that exist.
foreach(prop INTERFACE_INCLUDE_DIRECTORIES INTERFACE_SYSTEM_INCLUDE_DIRECTORIES)
  get_target_property(oiio_dirs OpenImageIO::OpenImageIO ${prop})
  if(oiio_dirs)
    set(oiio_kept)
    foreach(d ${oiio_dirs})
      if(EXISTS "${d}")
        list(APPEND oiio_kept "${d}")
      endif()
    endforeach()
    set_target_properties(OpenImageIO::OpenImageIO PROPERTIES ${prop} "${oiio_kept}")
  endif()
endforeach()
find_package(nlohmann_json 3 REQUIRED)
find_package(GTest REQUIRED)
find_package(glm QUIET)

# LUCENT_FUZZ: a build of only the libFuzzer targets (tests/fuzz, `make fuzz`),
# with clang, ASan and UBSan; everything they link is instrumented for the
# fuzzer's coverage. The OpenImageIO plugin (dlopened, not fuzzed) is added
# before the flags and stays uninstrumented.
option(LUCENT_FUZZ "Build only the libFuzzer targets (clang, -fsanitize=fuzzer,address,undefined)" OFF)
if(LUCENT_FUZZ AND NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "LUCENT_FUZZ needs clang: configure with CC=clang CXX=clang++ (make fuzz does)")
endif()

add_subdirectory(plugins)
if(LUCENT_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fsanitize=fuzzer-no-link
                      -fno-sanitize-recover=undefined -fno-omit-frame-pointer -O1 -g)
  add_link_options(-fsanitize=address,undefined)
endif()
add_subdirectory(core)
add_subdirectory(importers)
if(LUCENT_FUZZ)
  add_subdirectory(tests/fuzz)
  return()
endif()
add_subdirectory(reference)
add_subdirectory(apps)
add_subdirectory(capi)
add_subdirectory(blender_addon)

enable_testing()
add_subdirectory(tests)
