# One doctest binary; every tests/*_test.cpp joins it and each TEST_CASE is a
# CTest test of its own.
include(doctest)
file(GLOB_RECURSE HWSIM_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
list(FILTER HWSIM_TEST_SOURCES EXCLUDE REGEX ".*/peers/.*")
list(FILTER HWSIM_TEST_SOURCES EXCLUDE REGEX ".*/fuzz/fuzz_.*")
# The fuzz targets' bodies, for the regression inputs the suite replays.
list(APPEND HWSIM_TEST_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/targets.cpp)
list(REMOVE_DUPLICATES HWSIM_TEST_SOURCES)
add_executable(hwsim_tests main.cpp ${HWSIM_TEST_SOURCES})
target_link_libraries(hwsim_tests PRIVATE hwsim_host doctest::doctest)
target_include_directories(hwsim_tests PRIVATE ${CMAKE_SOURCE_DIR})
target_compile_definitions(hwsim_tests PRIVATE
  HWSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  HWSIM_BINARY="$<TARGET_FILE:hwsim>"
  HWSIM_TEST_OUT="${CMAKE_CURRENT_BINARY_DIR}/out"
  HWSIM_FUZZ_DIR="${CMAKE_CURRENT_SOURCE_DIR}/fuzz")
add_dependencies(hwsim_tests hwsim)
doctest_discover_tests(hwsim_tests)

# The layers hold: a file compiled with one layer's include path finds the
# headers of its own layer and those below, and not one of a layer above
# ("No such file"). Each layer's include path is its own folders and those of
# the layers it links (CMakeLists.txt, hwsim_layer).
set(HWSIM_LAYER_ROOTS hwsim_kernel hwsim_numerics hwsim_primitives hwsim_microcode hwsim_figures hwsim_benches hwsim_host)
set(HWSIM_LAYER_INCLUDES_hwsim_kernel hwsim_kernel)
set(HWSIM_LAYER_INCLUDES_hwsim_numerics hwsim_numerics)
set(HWSIM_LAYER_INCLUDES_hwsim_primitives hwsim_kernel hwsim_primitives)
set(HWSIM_LAYER_INCLUDES_hwsim_microcode hwsim_kernel hwsim_primitives hwsim_microcode)
set(HWSIM_LAYER_INCLUDES_hwsim_figures hwsim_kernel hwsim_numerics hwsim_primitives hwsim_microcode hwsim_figures)
set(HWSIM_LAYER_INCLUDES_hwsim_benches hwsim_kernel hwsim_numerics hwsim_primitives hwsim_microcode hwsim_figures
    hwsim_benches)
function(hwsim_layer_probe layer header expect)
  set(flags)
  foreach(l ${HWSIM_LAYER_INCLUDES_${layer}})
    list(APPEND flags -I${HWSIM_INCLUDE_ROOT}/${l})
  endforeach()
  set(name "layers: ${layer} ${expect} ${header}")
  add_test(NAME ${name}
    COMMAND ${CMAKE_CXX_COMPILER} -std=c++20 -fsyntax-only ${flags} "-DPROBE_HEADER=\"${header}\""
            ${CMAKE_CURRENT_SOURCE_DIR}/layers/probe.cpp)
  if(expect STREQUAL "cannot-include")
    set_tests_properties(${name} PROPERTIES PASS_REGULAR_EXPRESSION "${header}: No such file")
  endif()
endfunction()
hwsim_layer_probe(hwsim_kernel hwsim/core/module.hpp includes)
hwsim_layer_probe(hwsim_kernel blocks/primitives/adder.hpp cannot-include)
hwsim_layer_probe(hwsim_kernel host/render/render_types.hpp cannot-include)
hwsim_layer_probe(hwsim_numerics blocks/numerics/approx.hpp includes)
hwsim_layer_probe(hwsim_numerics hwsim/core/module.hpp cannot-include)
hwsim_layer_probe(hwsim_primitives blocks/primitives/adder.hpp includes)
hwsim_layer_probe(hwsim_primitives microcode/sequencer.hpp cannot-include)
hwsim_layer_probe(hwsim_microcode microcode/sequencer.hpp includes)
hwsim_layer_probe(hwsim_microcode blocks/figures/formats.hpp cannot-include)
hwsim_layer_probe(hwsim_figures blocks/figures/formats.hpp includes)
hwsim_layer_probe(hwsim_figures host/render/render_types.hpp cannot-include)
hwsim_layer_probe(hwsim_figures blocks/benches/bench.hpp cannot-include)
hwsim_layer_probe(hwsim_benches blocks/benches/bench.hpp includes)
hwsim_layer_probe(hwsim_benches host/render/render_types.hpp cannot-include)

# Every source laid out as .clang-format says (scripts/format.sh --check),
# where clang-format 14 is installed and the sources are a git work tree.
find_program(HWSIM_CLANG_FORMAT NAMES clang-format-14)
if(HWSIM_CLANG_FORMAT AND EXISTS ${CMAKE_SOURCE_DIR}/.git)
  add_test(NAME "sources: laid out as .clang-format says" COMMAND ${CMAKE_SOURCE_DIR}/scripts/format.sh --check)
  set_tests_properties("sources: laid out as .clang-format says" PROPERTIES ENVIRONMENT CLANG_FORMAT=${HWSIM_CLANG_FORMAT})
endif()
