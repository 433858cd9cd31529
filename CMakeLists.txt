cmake_minimum_required(VERSION 3.20)
project(hwsim VERSION 0.1 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(HWSIM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(HWSIM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
# libFuzzer targets (tests/fuzz, scripts/fuzz.sh): clang only, the whole
# project instrumented for coverage and under ASan and UBSan.
option(HWSIM_FUZZ "Build the libFuzzer targets of tests/fuzz (clang; implies the sanitizers)" OFF)
if(HWSIM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "HWSIM_FUZZ needs clang (-DCMAKE_CXX_COMPILER=clang++)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
add_compile_options(-Wall -Wextra -Wpedantic)
# GCC 12 warns falsely about std::string's memcpy at -O2 (GCC bug 105329).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options(-Wno-restrict)
endif()

find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(doctest REQUIRED)
find_package(glm REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(tinyobjloader REQUIRED)
# PNGs are written through libpng directly: the render's images need only
# it, not OpenImageIO's ~260 libraries (docs/ARCHITECTURE.md).
find_package(PNG REQUIRED)
# Debian's OpenImageIO CMake package names files that are not installed;
# pkg-config works.
find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)
# OpenImageIO is optional: only EXR output (--ref-exr) and the tests' image
# reading need it. Without it (not found, or -DHWSIM_WITH_OIIO=OFF) hwsim
# builds all the same and refuses --ref-exr with a one-line error.
option(HWSIM_WITH_OIIO "build the OpenImageIO module (EXR output, reading images)" ON)
if(HWSIM_WITH_OIIO)
  pkg_check_modules(OIIO IMPORTED_TARGET OpenImageIO)
endif()
if(NOT OIIO_FOUND)
  message(STATUS "OpenImageIO not used: hwsim is built without EXR output")
endif()
# Line editing for `hwsim step` at a terminal: libedit (BSD-licensed).
pkg_check_modules(LIBEDIT REQUIRED IMPORTED_TARGET libedit)

# Layers, each a target whose include path holds only its own folders, so a
# file that includes from a layer above its own does not compile (the test
# `layers` shows it). Each layer's folders are reached through links in the
# build tree (include/<layer>/blocks/primitives -> blocks/primitives), so an
# include names the whole path from the repository's root:
#   hwsim (kernel) <- blocks/numerics; blocks/primitives <- microcode <-
#   blocks/figures (devices) <- blocks/benches <- host.
set(HWSIM_INCLUDE_ROOT ${CMAKE_CURRENT_BINARY_DIR}/include)
function(hwsim_layer target)
  foreach(folder ${ARGN})
    set(link ${HWSIM_INCLUDE_ROOT}/${target}/${folder})
    get_filename_component(parent ${link} DIRECTORY)
    file(MAKE_DIRECTORY ${parent})
    if(NOT EXISTS ${link})
      file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/${folder} ${link} SYMBOLIC)
    endif()
  endforeach()
  get_target_property(type ${target} TYPE)
  if(type STREQUAL "INTERFACE_LIBRARY")
    target_include_directories(${target} INTERFACE ${HWSIM_INCLUDE_ROOT}/${target})
  else()
    target_include_directories(${target} PUBLIC ${HWSIM_INCLUDE_ROOT}/${target})
  endif()
endfunction()

# Text files built into the binary (scripts/embed.cmake says how), so the
# tool needs none of them at run time: a table of {key, text} that
# NAMESPACE::FUNCTION() returns, keyed by file stem or by path from the root.
function(hwsim_embed target name)
  cmake_parse_arguments(E "" "KEY;INCLUDE;TYPE;NAMESPACE;FUNCTION" "FILES" ${ARGN})
  set(out ${CMAKE_CURRENT_BINARY_DIR}/generated/${name}.cpp)
  add_custom_command(
    OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} -DOUT=${out} -DFILES="${E_FILES}" -DKEY=${E_KEY} -DROOT=${CMAKE_CURRENT_SOURCE_DIR}
            -DINCLUDE=${E_INCLUDE} -DTYPE=${E_TYPE} -DNAMESPACE=${E_NAMESPACE} -DFUNCTION=${E_FUNCTION}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/scripts/embed.cmake
    DEPENDS ${E_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/scripts/embed.cmake
    COMMENT "Embedding ${name}")
  target_sources(${target} PRIVATE ${out})
endfunction()

file(GLOB_RECURSE HWSIM_KERNEL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/hwsim/*.cpp)
add_library(hwsim_kernel ${HWSIM_KERNEL_SOURCES})
# The fixed-point headers, which the compiled schedule's C++ includes.
hwsim_embed(hwsim_kernel fixed_sources KEY path INCLUDE hwsim/core/embedded.hpp TYPE hwsim::EmbeddedFile
  NAMESPACE hwsim::compiled FUNCTION kernel_sources
  FILES ${CMAKE_CURRENT_SOURCE_DIR}/hwsim/fixed/format.hpp ${CMAKE_CURRENT_SOURCE_DIR}/hwsim/fixed/requantize.hpp)
hwsim_layer(hwsim_kernel hwsim)
target_link_libraries(hwsim_kernel PUBLIC fmt::fmt ${CMAKE_DL_LIBS})
# The compiled schedule builds netlists with the compiler hwsim is built with
# (HWSIM_CXX overrides it at run time).
target_compile_definitions(hwsim_kernel PRIVATE HWSIM_DEFAULT_CXX="${CMAKE_CXX_COMPILER}")

# The mathematics the figures' constants come from (fits, coefficient sets),
# in double: no hardware below it.
file(GLOB HWSIM_NUMERICS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/blocks/numerics/*.cpp)
add_library(hwsim_numerics ${HWSIM_NUMERICS_SOURCES})
hwsim_layer(hwsim_numerics blocks/numerics)
target_link_libraries(hwsim_numerics PUBLIC fmt::fmt)

# The primitives are headers; the library holds their ops' text, which the
# compiled schedule's C++ includes (blocks/primitives/op_sources.hpp).
file(GLOB HWSIM_OPS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/blocks/primitives/ops/*.hpp)
add_library(hwsim_primitives STATIC)
hwsim_embed(hwsim_primitives op_sources KEY path INCLUDE hwsim/core/embedded.hpp TYPE hwsim::EmbeddedFile
  NAMESPACE hwsim::blocks FUNCTION op_sources FILES ${HWSIM_OPS})
hwsim_layer(hwsim_primitives blocks/primitives)
target_link_libraries(hwsim_primitives PUBLIC hwsim_kernel)

# Microprograms are text files in microcode/, built into the binary so the
# tool works from any directory; so is the sequencer's op.
file(GLOB HWSIM_MICROPROGRAMS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/microcode/*.uc)
file(GLOB HWSIM_MICROCODE_OPS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/microcode/ops/*.hpp)
add_library(hwsim_microcode
  microcode/assembler.cpp
  microcode/sequencer.cpp
)
hwsim_embed(hwsim_microcode microprograms KEY stem INCLUDE hwsim/core/embedded.hpp TYPE hwsim::EmbeddedFile
  NAMESPACE hwsim::microcode::detail FUNCTION embedded_programs FILES ${HWSIM_MICROPROGRAMS})
hwsim_embed(hwsim_microcode microcode_op_sources KEY path INCLUDE hwsim/core/embedded.hpp
  TYPE hwsim::EmbeddedFile NAMESPACE hwsim::microcode FUNCTION op_sources FILES ${HWSIM_MICROCODE_OPS})
hwsim_layer(hwsim_microcode microcode)
target_link_libraries(hwsim_microcode PUBLIC hwsim_primitives)

file(GLOB_RECURSE HWSIM_FIGURE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/blocks/figures/*.cpp)
add_library(hwsim_figures ${HWSIM_FIGURE_SOURCES})
hwsim_layer(hwsim_figures blocks/figures)
target_link_libraries(hwsim_figures PUBLIC hwsim_microcode hwsim_numerics)

# The benches: what a user drives each device with (ports as values, float
# references, sweeps, parameters, the catalogue), and the span set-up.
file(GLOB_RECURSE HWSIM_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/blocks/benches/*.cpp)
add_library(hwsim_benches ${HWSIM_BENCH_SOURCES})
hwsim_layer(hwsim_benches blocks/benches)
target_link_libraries(hwsim_benches PUBLIC hwsim_figures)

file(GLOB_RECURSE HWSIM_HOST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/host/*.cpp)
list(FILTER HWSIM_HOST_SOURCES EXCLUDE REGEX ".*/host/cli/main\\.cpp$")
list(FILTER HWSIM_HOST_SOURCES EXCLUDE REGEX ".*/host/image/oiio/.*")
add_library(hwsim_host ${HWSIM_HOST_SOURCES})
hwsim_layer(hwsim_host host)
target_link_libraries(hwsim_host PUBLIC hwsim_benches CLI11::CLI11 nlohmann_json::nlohmann_json glm::glm
  tomlplusplus::tomlplusplus tinyobjloader::tinyobjloader PNG::PNG Threads::Threads ${CMAKE_DL_LIBS})
target_link_libraries(hwsim_host PRIVATE PkgConfig::LIBEDIT)
# OpenImageIO only in a module loaded on the first EXR written or image read
# (host/image/oiio/module.h says why), built beside the hwsim executable.
if(OIIO_FOUND)
  add_library(hwsim_oiio MODULE host/image/oiio/module.cpp)
  target_include_directories(hwsim_oiio PRIVATE ${HWSIM_INCLUDE_ROOT}/hwsim_host)
  target_link_libraries(hwsim_oiio PRIVATE PkgConfig::OIIO)
  set_target_properties(hwsim_oiio PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  add_dependencies(hwsim_host hwsim_oiio)
endif()
# Only the module's loader needs to know (so that the host's other objects
# compile alike with and without it, and in any build folder).
if(OIIO_FOUND)
  set_source_files_properties(host/image/image.cpp PROPERTIES
    COMPILE_DEFINITIONS "HWSIM_MODULE_DIR=\"${CMAKE_CURRENT_BINARY_DIR}\";HWSIM_HAVE_OIIO=1")
else()
  set_source_files_properties(host/image/image.cpp PROPERTIES COMPILE_DEFINITIONS "HWSIM_HAVE_OIIO=0")
endif()
# Shipped scenes (scenes/*.toml), built into the binary like the microprograms.
file(GLOB HWSIM_SCENES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/scenes/*.toml)
hwsim_embed(hwsim_host scenes KEY stem INCLUDE host/render/scene.hpp TYPE EmbeddedScene
  NAMESPACE hwsim::render::detail FUNCTION embedded_scenes FILES ${HWSIM_SCENES})
# The committed synthesis of every method (scripts/synth-ice40.sh), which
# hwsim report shows without running the tools.
hwsim_embed(hwsim_host synth_data KEY stem INCLUDE hwsim/core/embedded.hpp TYPE hwsim::EmbeddedFile
  NAMESPACE hwsim::host::report::detail FUNCTION embedded_synth
  FILES ${CMAKE_CURRENT_SOURCE_DIR}/docs/report/synth-ice40.json)
# The host's own ops (the render's host scope), for the compiled schedule.
hwsim_embed(hwsim_host host_op_sources KEY path INCLUDE hwsim/core/embedded.hpp TYPE hwsim::EmbeddedFile
  NAMESPACE hwsim::render FUNCTION host_op_sources FILES ${CMAKE_CURRENT_SOURCE_DIR}/host/render/ops/host_scope.hpp)
# The primitives' Verilog modules, which `hwsim verilog` writes beside a
# schematic's export.
file(GLOB HWSIM_VERILOG_LIBRARY CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/blocks/primitives/verilog/*.v)
hwsim_embed(hwsim_host verilog_library KEY path INCLUDE hwsim/core/embedded.hpp TYPE hwsim::EmbeddedFile
  NAMESPACE hwsim::hardware FUNCTION verilog_library FILES ${HWSIM_VERILOG_LIBRARY})

# `hwsim --version`: the commit and compiler, written at every build (only a
# change of them rebuilds the one file).
set(HWSIM_VERSION_GEN ${CMAKE_CURRENT_BINARY_DIR}/generated/version.cpp)
add_custom_target(hwsim_version
  COMMAND ${CMAKE_COMMAND} -DOUT=${HWSIM_VERSION_GEN} -DSRC=${CMAKE_CURRENT_SOURCE_DIR}
          -DVERSION=${PROJECT_VERSION} "-DCOMPILER=${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}"
          -DBUILD_TYPE=${CMAKE_BUILD_TYPE} -P ${CMAKE_CURRENT_SOURCE_DIR}/host/cli/version.cmake
  BYPRODUCTS ${HWSIM_VERSION_GEN}
  COMMENT "Version text")
add_executable(hwsim host/cli/main.cpp ${HWSIM_VERSION_GEN})
add_dependencies(hwsim hwsim_version)
target_link_libraries(hwsim PRIVATE hwsim_host)

# CPU micro-benchmarks of the thesis's speed claims (built if Google Benchmark is installed).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()

# `hwsim bench`'s peers (Verilator, Icarus, SystemC, hand-written), built
# only on request (`--target peers`) and only those whose packages exist.
add_subdirectory(tests/peers EXCLUDE_FROM_ALL)
set_property(SOURCE host/bench/cmd_bench.cpp APPEND PROPERTY COMPILE_DEFINITIONS
  HWSIM_PEERS_DIR="${CMAKE_CURRENT_BINARY_DIR}/tests/peers" HWSIM_PEERS_CONFIGURED="${HWSIM_PEERS_CONFIGURED}"
  HWSIM_SOURCE_ROOT="${CMAKE_CURRENT_SOURCE_DIR}" HWSIM_BUILD_ROOT="${CMAKE_CURRENT_BINARY_DIR}")

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
if(HWSIM_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
