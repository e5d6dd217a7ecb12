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
option(PRISME_BUILD_FUZZERS "Build the libFuzzer targets in fuzz/ (clang only, instruments prisme_lib)" OFF)
# Sanitizers for prisme_lib, prisme, the tests and the benchmarks, e.g. "address,undefined"
# (GCC or clang). The table generator stays uninstrumented: it only runs at build time.
set(PRISME_SANITIZE "" CACHE STRING "Sanitizers to build with (-fsanitize=...), empty for none")
# An existing Jakob-Hanika table (a generated/rgb2spec_srgb.bin of another build) to embed
# instead of fitting one: sanitizer and fuzzer builds need not fit it again.
set(PRISME_RGB2SPEC_TABLE "" CACHE FILEPATH "Existing rgb2spec table to embed, empty to generate")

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
# PLY and glTF meshes (geometry/mesh_file_loader.h).
find_package(assimp 5.2 REQUIRED)
find_package(TBB REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PNG REQUIRED)
# Texture images (PNG, JPEG, TIFF, EXR, ...) are read through OpenImageIO, in a module loaded
# on demand (src/textures/image_codec.h says why).
find_package(OpenImageIO CONFIG REQUIRED)
# Debian 12's OpenImageIO targets declare /usr/include/opencv4 (its build had OpenCV), which
# exists only with libopencv-dev installed; prisme uses none of OpenCV, so the directory is
# dropped when absent.
foreach(_prop INTERFACE_INCLUDE_DIRECTORIES INTERFACE_SYSTEM_INCLUDE_DIRECTORIES)
  get_target_property(_oiio_inc OpenImageIO::OpenImageIO ${_prop})
  if(_oiio_inc AND NOT EXISTS /usr/include/opencv4)
    list(REMOVE_ITEM _oiio_inc /usr/include/opencv4)
    set_target_properties(OpenImageIO::OpenImageIO PROPERTIES ${_prop} "${_oiio_inc}")
  endif()
endforeach()
find_package(Threads REQUIRED)

set(PRISME_WARNINGS -Wall -Wextra -Wpedantic -Wshadow=local -Wno-missing-field-initializers)
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  # clang spells GCC's -Wshadow=local this way.
  list(TRANSFORM PRISME_WARNINGS REPLACE "^-Wshadow=local$" "-Wshadow-uncaptured-local")
endif()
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
# The image module is a shared object of its own (below).
list(FILTER PRISME_SOURCES EXCLUDE REGEX ".*/src/textures/oiio_codec\\.cpp$")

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
if(PRISME_RGB2SPEC_TABLE)
  set(_rgb2spec_exclude EXCLUDE_FROM_ALL)
endif()
add_executable(prisme_rgb2spec_gen ${_rgb2spec_exclude}
  src/tools/rgb2spec_gen.cpp src/core/error.cpp src/core/file_text.cpp src/spectral/spectrum_file.cpp
  src/spectral/spectral_curve.cpp src/spectral/spectrum_library.cpp src/spectral/cie.cpp
  src/spectral/colorimetry.cpp src/spectral/rgb_upsampling_fit.cpp)
target_include_directories(prisme_rgb2spec_gen PRIVATE ${CMAKE_SOURCE_DIR}/src)
# Optimised even in Debug builds: the fit would otherwise take minutes.
target_compile_options(prisme_rgb2spec_gen PRIVATE ${PRISME_WARNINGS} $<$<CONFIG:Debug>:-O2>)
target_compile_definitions(prisme_rgb2spec_gen PRIVATE GLM_FORCE_XYZW_ONLY GLM_ENABLE_EXPERIMENTAL)
target_link_libraries(prisme_rgb2spec_gen PRIVATE prisme_data glm::glm TBB::tbb)
if(PRISME_RGB2SPEC_TABLE)
  if(NOT EXISTS ${PRISME_RGB2SPEC_TABLE})
    message(FATAL_ERROR "PRISME_RGB2SPEC_TABLE: no file ${PRISME_RGB2SPEC_TABLE}")
  endif()
  # Its header (magic, version, resolution, size) is checked where it is read
  # (spectral/rgb_upsampling.cpp), so a stale table fails loudly, not silently.
  add_custom_command(
    OUTPUT ${PRISME_RGB2SPEC_BIN}
    COMMAND ${CMAKE_COMMAND} -E copy ${PRISME_RGB2SPEC_TABLE} ${PRISME_RGB2SPEC_BIN}
    DEPENDS ${PRISME_RGB2SPEC_TABLE}
    COMMENT "Copying the Jakob-Hanika sRGB table from ${PRISME_RGB2SPEC_TABLE}"
    VERBATIM)
else()
  add_custom_command(
    OUTPUT ${PRISME_RGB2SPEC_BIN}
    COMMAND prisme_rgb2spec_gen ${PRISME_RGB2SPEC_RES} ${PRISME_RGB2SPEC_BIN}
    DEPENDS prisme_rgb2spec_gen
    COMMENT "Fitting the Jakob-Hanika sRGB table (resolution ${PRISME_RGB2SPEC_RES})"
    VERBATIM)
endif()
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
# -fno-lto: a top-level asm block defines symbols that link-time optimisation would drop.
set_source_files_properties(${PRISME_RGB2SPEC_EMBED} PROPERTIES OBJECT_DEPENDS ${PRISME_RGB2SPEC_BIN}
                            COMPILE_OPTIONS -fno-lto)
list(APPEND PRISME_SOURCES ${PRISME_RGB2SPEC_EMBED} ${PRISME_RGB2SPEC_BIN})
# --- rgb2spec table (end)

add_library(prisme_lib STATIC ${PRISME_SOURCES})
# The per-channel spectral kernels: without errno from std::sqrt and with floating-point
# operations allowed to run speculatively, their branch-free loops vectorise. Neither flag
# changes a computed value (unlike -ffast-math: no reassociation, no finite-math
# assumption); prisme reads neither errno nor the floating-point exception flags.
set_source_files_properties(${CMAKE_SOURCE_DIR}/src/materials/fresnel.cpp
                            PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math")
target_include_directories(prisme_lib PUBLIC ${CMAKE_SOURCE_DIR}/src ${CMAKE_BINARY_DIR}/generated)
target_compile_options(prisme_lib PRIVATE ${PRISME_WARNINGS})
target_compile_definitions(prisme_lib PUBLIC PRISME_VERSION="${PROJECT_VERSION}"
                           GLM_FORCE_XYZW_ONLY GLM_ENABLE_EXPERIMENTAL)
target_link_libraries(prisme_lib PUBLIC prisme_data embree OpenEXR::OpenEXR OpenColorIO::OpenColorIO
                      glm::glm tinyobjloader::tinyobjloader assimp::assimp TBB::tbb CLI11::CLI11 PNG::PNG
                      Threads::Threads ${CMAKE_DL_LIBS})

# The image module: OpenImageIO and the ~260 libraries it brings are loaded only when a file
# is read or written through it, never at the start of every program. Built beside the
# executables, where the loader looks for it first; the loader also knows its build path.
add_library(prisme_oiio MODULE src/textures/oiio_codec.cpp)
set_target_properties(prisme_oiio PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
target_include_directories(prisme_oiio PRIVATE ${CMAKE_SOURCE_DIR}/src)
target_compile_options(prisme_oiio PRIVATE ${PRISME_WARNINGS})
target_link_libraries(prisme_oiio PRIVATE OpenImageIO::OpenImageIO)
add_dependencies(prisme_lib prisme_oiio)
set_source_files_properties(${CMAKE_SOURCE_DIR}/src/textures/image_codec_loader.cpp PROPERTIES
                            COMPILE_DEFINITIONS "PRISME_IMAGE_MODULE_BUILT=\"$<TARGET_FILE:prisme_oiio>\"")

# Sanitizer flags go on prisme_lib and everything built on it, never on the table generator
# (uninstrumented it fits the table in seconds). -fno-sanitize-recover makes the first
# undefined-behaviour report fail the test instead of printing and going on.
set(PRISME_INSTRUMENT_FLAGS "")
if(PRISME_SANITIZE)
  list(APPEND PRISME_INSTRUMENT_FLAGS -fsanitize=${PRISME_SANITIZE})
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    # GCC 12's flow warnings misfire on instrumented code, inside libstdc++'s own headers
    # (std::regex's std::function states, std::string's memcpy); the plain build keeps them.
    list(APPEND PRISME_INSTRUMENT_FLAGS -Wno-maybe-uninitialized -Wno-restrict)
  endif()
endif()
if(PRISME_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "PRISME_BUILD_FUZZERS needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # The library gets coverage hooks without libFuzzer's main; each target links it.
  list(APPEND PRISME_INSTRUMENT_FLAGS -fsanitize=fuzzer-no-link,address,undefined)
endif()
if(PRISME_INSTRUMENT_FLAGS)
  list(APPEND PRISME_INSTRUMENT_FLAGS -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_compile_options(prisme_lib PUBLIC ${PRISME_INSTRUMENT_FLAGS})
  target_link_options(prisme_lib PUBLIC ${PRISME_INSTRUMENT_FLAGS})
endif()

add_executable(prisme src/app/main.cpp)
target_compile_options(prisme PRIVATE ${PRISME_WARNINGS})
target_link_libraries(prisme PRIVATE prisme_lib)

# Writes the procedural sky that scenes/environment/sky.exr was made with (run by hand).
add_executable(prisme_make_sky EXCLUDE_FROM_ALL src/tools/make_sky.cpp)
target_compile_options(prisme_make_sky PRIVATE ${PRISME_WARNINGS})
target_link_libraries(prisme_make_sky PRIVATE prisme_lib)

# Writes the tile texture of scenes/textures/ (run by hand).
add_executable(prisme_make_texture EXCLUDE_FROM_ALL src/tools/make_texture.cpp)
target_compile_options(prisme_make_texture PRIVATE ${PRISME_WARNINGS})
target_link_libraries(prisme_make_texture PRIVATE prisme_lib)

# Writes the spectral texture of scenes/textures/ (run by hand).
add_executable(prisme_make_spectral_texture EXCLUDE_FROM_ALL src/tools/make_spectral_texture.cpp)
target_compile_options(prisme_make_spectral_texture PRIVATE ${PRISME_WARNINGS})
target_link_libraries(prisme_make_spectral_texture PRIVATE prisme_lib)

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
  # CTest runs the cases in groups of a suite's cases, one process each (cmake/gtest_groups.cmake
  # says why), listed again after every build of the test binary.
  set(PRISME_TEST_GROUP_SIZE 24 CACHE STRING "Most test cases CTest runs in one process")
  set(PRISME_TEST_EXCLUDE "" CACHE STRING "Test cases CTest leaves out (Suite.Case,...)")
  set(PRISME_TEST_GROUPS ${CMAKE_BINARY_DIR}/prisme_tests_groups.cmake)
  add_custom_command(
    TARGET prisme_tests POST_BUILD
    COMMAND ${CMAKE_COMMAND} -DTEST_EXECUTABLE=$<TARGET_FILE:prisme_tests>
            -DTEST_WORKING_DIR=${CMAKE_BINARY_DIR} -DCTEST_FILE=${PRISME_TEST_GROUPS}
            -DGROUP_SIZE=${PRISME_TEST_GROUP_SIZE} -DEXCLUDE=${PRISME_TEST_EXCLUDE}
            -P ${CMAKE_SOURCE_DIR}/cmake/gtest_groups.cmake
    VERBATIM)
  file(WRITE ${CMAKE_BINARY_DIR}/prisme_tests_include.cmake
       "if(EXISTS [==[${PRISME_TEST_GROUPS}]==])\n"
       "  include([==[${PRISME_TEST_GROUPS}]==])\n"
       "else()\n"
       "  add_test(prisme_tests_NOT_BUILT prisme_tests_NOT_BUILT)\n"
       "endif()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_BINARY_DIR}/prisme_tests_include.cmake)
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
  # It writes its test files with OpenImageIO's tile options, which the module does not offer.
  target_link_libraries(texture_tiles PRIVATE OpenImageIO::OpenImageIO)
endif()

if(PRISME_BUILD_FUZZERS)
  # One libFuzzer target per input format (fuzz/README.md); fuzz/run.sh builds and runs them.
  file(GLOB PRISME_FUZZ_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/fuzz/*_fuzzer.cpp)
  foreach(src ${PRISME_FUZZ_SOURCES})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_compile_options(${name} PRIVATE ${PRISME_WARNINGS} -fsanitize=fuzzer)
    target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR})
    target_compile_definitions(${name} PRIVATE PRISME_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
    target_link_libraries(${name} PRIVATE prisme_lib)
  endforeach()
endif()
