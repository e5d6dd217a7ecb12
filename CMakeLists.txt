cmake_minimum_required(VERSION 3.25)
project(prisme VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(PRISME_BUILD_TESTS "Build the GoogleTest suite" ON)
option(PRISME_BUILD_BENCHMARKS "Build the benchmarks" ON)
option(PRISME_WERROR "Treat warnings as errors" OFF)

# Every dependency is a Debian 12 package found through its own CMake config.
find_package(embree 3 REQUIRED)
find_package(OpenEXR 3 REQUIRED)
# Debian 12 installs OpenColorIOConfig.cmake directly in /usr/share/cmake, outside the
# default search layout, hence the hint.
find_package(OpenColorIO 2.1 REQUIRED HINTS /usr/share/cmake)
# ...and its targets file then computes an empty prefix, so the include directory it
# declares is "/include"; the headers are in /usr/include/OpenColorIO.
get_target_property(_ocio_inc OpenColorIO::OpenColorIO INTERFACE_INCLUDE_DIRECTORIES)
if(_ocio_inc STREQUAL "/include")
  set_target_properties(OpenColorIO::OpenColorIO PROPERTIES INTERFACE_INCLUDE_DIRECTORIES /usr/include)
endif()
find_package(glm REQUIRED)
find_package(tinyobjloader REQUIRED)
find_package(TBB REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PNG REQUIRED)
find_package(Threads REQUIRED)

set(PRISME_WARNINGS -Wall -Wextra -Wpedantic -Wshadow=local -Wno-missing-field-initializers)
if(PRISME_WERROR)
  list(APPEND PRISME_WARNINGS -Werror)
endif()

# Spectral data and the Jakob-Hanika table are embedded into the binary so it runs
# from any directory; see cmake/EmbedFiles.cmake.
include(cmake/EmbedFiles.cmake)
file(GLOB PRISME_SPECTRA CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/spectra/*.spd ${CMAKE_SOURCE_DIR}/spectra/*.csv
     ${CMAKE_SOURCE_DIR}/spectra/bispectral/*.BFC)
prisme_embed_files(OUTPUT ${CMAKE_BINARY_DIR}/generated/embedded_spectra.cpp
                   NAMESPACE prisme::embedded FILES ${PRISME_SPECTRA})

file(GLOB_RECURSE PRISME_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/*.cpp)
list(FILTER PRISME_SOURCES EXCLUDE REGEX ".*/src/app/main\\.cpp$")
list(FILTER PRISME_SOURCES EXCLUDE REGEX ".*/src/tools/.*")

add_library(prisme_data STATIC ${CMAKE_BINARY_DIR}/generated/embedded_spectra.cpp)
target_include_directories(prisme_data PUBLIC ${CMAKE_SOURCE_DIR}/src)

# --- rgb2spec table (begin)
# Jakob & Hanika (2019) RGB -> spectrum coefficients for linear sRGB, fitted at build time.
# The generator is built from the few sources it needs: linking prisme_lib would be a cycle,
# since prisme_lib embeds its output. The table (~9 MB at res 64) goes in through .incbin,
# not a C++ literal, so compiling it costs nothing.
set(PRISME_RGB2SPEC_RES 64)
set(PRISME_RGB2SPEC_BIN ${CMAKE_BINARY_DIR}/generated/rgb2spec_srgb.bin)
set(PRISME_RGB2SPEC_EMBED ${CMAKE_BINARY_DIR}/generated/rgb2spec_srgb_embed.cpp)
add_executable(prisme_rgb2spec_gen
  src/tools/rgb2spec_gen.cpp src/core/error.cpp src/spectral/spectrum_file.cpp
  src/spectral/spectral_curve.cpp src/spectral/spectrum_library.cpp src/spectral/cie.cpp
  src/spectral/colorimetry.cpp src/spectral/rgb_upsampling_fit.cpp)
target_include_directories(prisme_rgb2spec_gen PRIVATE ${CMAKE_SOURCE_DIR}/src)
# Optimised even in Debug builds: the fit would otherwise take minutes.
target_compile_options(prisme_rgb2spec_gen PRIVATE ${PRISME_WARNINGS} $<$<CONFIG:Debug>:-O2>)
target_compile_definitions(prisme_rgb2spec_gen PRIVATE GLM_FORCE_XYZW_ONLY GLM_ENABLE_EXPERIMENTAL)
target_link_libraries(prisme_rgb2spec_gen PRIVATE prisme_data glm::glm TBB::tbb)
add_custom_command(
  OUTPUT ${PRISME_RGB2SPEC_BIN}
  COMMAND prisme_rgb2spec_gen ${PRISME_RGB2SPEC_RES} ${PRISME_RGB2SPEC_BIN}
  DEPENDS prisme_rgb2spec_gen
  COMMENT "Fitting the Jakob-Hanika sRGB table (resolution ${PRISME_RGB2SPEC_RES})"
  VERBATIM)
file(CONFIGURE OUTPUT ${PRISME_RGB2SPEC_EMBED} @ONLY CONTENT [=[
// Generated from CMakeLists.txt (rgb2spec block); read by spectral/rgb_upsampling.cpp.
__asm__(".pushsection .rodata.prisme_rgb2spec, \"a\", @progbits\n"
        ".balign 64\n"
        ".globl prisme_rgb2spec_srgb_begin\n"
        ".hidden prisme_rgb2spec_srgb_begin\n"
        "prisme_rgb2spec_srgb_begin:\n"
        ".incbin \"@PRISME_RGB2SPEC_BIN@\"\n"
        ".globl prisme_rgb2spec_srgb_end\n"
        ".hidden prisme_rgb2spec_srgb_end\n"
        "prisme_rgb2spec_srgb_end:\n"
        ".popsection\n");
]=])
# The compiler cannot see the .incbin dependency, hence OBJECT_DEPENDS; listing the .bin as
# a source of prisme_lib attaches the custom command to it.
set_source_files_properties(${PRISME_RGB2SPEC_EMBED} PROPERTIES OBJECT_DEPENDS ${PRISME_RGB2SPEC_BIN})
list(APPEND PRISME_SOURCES ${PRISME_RGB2SPEC_EMBED} ${PRISME_RGB2SPEC_BIN})
# --- rgb2spec table (end)

add_library(prisme_lib STATIC ${PRISME_SOURCES})
target_include_directories(prisme_lib PUBLIC ${CMAKE_SOURCE_DIR}/src ${CMAKE_BINARY_DIR}/generated)
target_compile_options(prisme_lib PRIVATE ${PRISME_WARNINGS})
target_compile_definitions(prisme_lib PUBLIC PRISME_VERSION="${PROJECT_VERSION}"
                           GLM_FORCE_XYZW_ONLY GLM_ENABLE_EXPERIMENTAL)
target_link_libraries(prisme_lib PUBLIC prisme_data embree OpenEXR::OpenEXR OpenColorIO::OpenColorIO
                      glm::glm tinyobjloader::tinyobjloader TBB::tbb CLI11::CLI11 PNG::PNG
                      Threads::Threads)

add_executable(prisme src/app/main.cpp)
target_compile_options(prisme PRIVATE ${PRISME_WARNINGS})
target_link_libraries(prisme PRIVATE prisme_lib)

if(PRISME_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  file(GLOB_RECURSE PRISME_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/*_test.cpp)
  add_executable(prisme_tests ${PRISME_TEST_SOURCES})
  target_compile_options(prisme_tests PRIVATE ${PRISME_WARNINGS})
  target_compile_definitions(prisme_tests PRIVATE PRISME_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                             PRISME_BINARY="$<TARGET_FILE:prisme>")
  target_link_libraries(prisme_tests PRIVATE prisme_lib GTest::gtest GTest::gtest_main)
  add_dependencies(prisme_tests prisme)
  include(GoogleTest)
  gtest_discover_tests(prisme_tests WORKING_DIRECTORY ${CMAKE_BINARY_DIR} DISCOVERY_TIMEOUT 60)
endif()

if(PRISME_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  file(GLOB PRISME_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/benchmarks/*.cpp)
  foreach(src ${PRISME_BENCH_SOURCES})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_compile_options(${name} PRIVATE ${PRISME_WARNINGS})
    target_compile_definitions(${name} PRIVATE PRISME_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
    target_link_libraries(${name} PRIVATE prisme_lib benchmark::benchmark)
  endforeach()
endif()
