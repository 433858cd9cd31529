# The peers `hwsim bench` measures hwsim against: the same schematics as a
# hand-written C++ loop (always built), as Verilog for Verilator and Icarus
# and as SystemC (each built only when its Debian package is installed:
# verilator, iverilog, libsystemc-dev). Everything lands in this build
# directory, where the bench looks for it (peer_<id>_<engine>, <id>_icarus.vvp).
set(PEERS_SRC ${CMAKE_CURRENT_SOURCE_DIR})
set(PEERS_OUT ${CMAKE_CURRENT_BINARY_DIR})
set(PEER_SCHEMATICS fig3_2 fig3_6)
# The peers are measured, not tested: optimised like hwsim's Release build
# whatever the build type, and -O3 as Verilator's own default.
set(PEER_CXX_FLAGS -O3)

# ROM images from hwsim's own schematics, so every engine holds the same words.
add_executable(peer_gen_roms gen_roms.cpp)
target_link_libraries(peer_gen_roms PRIVATE hwsim_benches)
set(PEER_ROMS ${PEERS_OUT}/fig3_2_prom.hex ${PEERS_OUT}/fig3_2_crom.hex ${PEERS_OUT}/fig3_6_prom.hex
    ${PEERS_OUT}/fig3_6_crom.hex)
add_custom_command(OUTPUT ${PEER_ROMS}
  COMMAND peer_gen_roms ${PEERS_OUT}
  DEPENDS peer_gen_roms
  COMMENT "Peers: ROM images from the schematics")
add_custom_target(peer_roms DEPENDS ${PEER_ROMS})

set(PEER_TARGETS peer_roms)

# A peer program in C++, the repository root on its include path.
function(peer_program target source)
  add_executable(${target} ${source})
  target_include_directories(${target} PRIVATE ${CMAKE_SOURCE_DIR})
  target_compile_options(${target} PRIVATE ${PEER_CXX_FLAGS})
  set(PEER_TARGETS ${PEER_TARGETS} ${target} PARENT_SCOPE)
endfunction()

# Hand-written loops.
foreach(id ${PEER_SCHEMATICS})
  peer_program(peer_${id}_handwritten handwritten_${id}.cpp)
endforeach()

# Icarus Verilog: the testbench and the netlist compiled to a vvp script.
find_program(IVERILOG_EXECUTABLE iverilog)
find_program(VVP_EXECUTABLE vvp)
if(IVERILOG_EXECUTABLE AND VVP_EXECUTABLE)
  foreach(id ${PEER_SCHEMATICS})
    add_custom_command(OUTPUT ${PEERS_OUT}/${id}_icarus.vvp
      COMMAND ${IVERILOG_EXECUTABLE} -g2005 -Wall -I${PEERS_SRC} -o ${PEERS_OUT}/${id}_icarus.vvp
              ${PEERS_SRC}/primitives.v ${PEERS_SRC}/${id}.v ${PEERS_SRC}/${id}_tb.v
      DEPENDS ${PEERS_SRC}/primitives.v ${PEERS_SRC}/${id}.v ${PEERS_SRC}/${id}_tb.v ${PEERS_SRC}/workload.vh
      COMMENT "Peers: Icarus ${id}")
    add_custom_target(peer_${id}_icarus DEPENDS ${PEERS_OUT}/${id}_icarus.vvp)
    list(APPEND PEER_TARGETS peer_${id}_icarus)
  endforeach()
  message(STATUS "bench peers: Icarus Verilog (${IVERILOG_EXECUTABLE})")
else()
  message(STATUS "bench peers: no Icarus Verilog (apt-get install iverilog)")
endif()

# Verilator: the same Verilog, -O3, one thread; a C++ harness drives it. Run
# at build time (verilator --build), never at configure time, so that a
# Verilog mistake can only break the target `peers`, not the project.
find_program(VERILATOR_EXECUTABLE verilator)
if(VERILATOR_EXECUTABLE)
  foreach(id ${PEER_SCHEMATICS})
    foreach(trace off on)
      set(t peer_${id}_verilator)
      set(extra)
      if(trace STREQUAL on)
        set(t peer_${id}_verilator_trace)
        set(extra --trace --no-trace-params -CFLAGS -DPEER_TRACE=1)
      endif()
      set(mdir ${PEERS_OUT}/verilated_${t})
      add_custom_command(OUTPUT ${PEERS_OUT}/${t}
        COMMAND ${CMAKE_COMMAND} -E env MAKEFLAGS= ${VERILATOR_EXECUTABLE} --cc --exe --build -j 1 -O3 --x-assign fast --x-initial fast -Wno-fatal
                --top-module ${id} --prefix V${id} --Mdir ${mdir} ${extra}
                -CFLAGS -O3 -CFLAGS -I${CMAKE_SOURCE_DIR}
                -MAKEFLAGS "OPT_FAST=-O3 OPT_SLOW=-O3 OPT_GLOBAL=-O3"
                ${PEERS_SRC}/primitives.v ${PEERS_SRC}/${id}.v ${PEERS_SRC}/verilator_${id}.cpp
        COMMAND ${CMAKE_COMMAND} -E copy ${mdir}/V${id} ${PEERS_OUT}/${t}
        DEPENDS ${PEERS_SRC}/primitives.v ${PEERS_SRC}/${id}.v ${PEERS_SRC}/verilator_${id}.cpp
                ${PEERS_SRC}/peer_common.hpp ${PEERS_SRC}/verilator_peer.hpp ${CMAKE_SOURCE_DIR}/host/bench/workload.hpp
                ${CMAKE_SOURCE_DIR}/blocks/numerics/splitmix.hpp
        COMMENT "Peers: Verilator ${t}"
        VERBATIM)
      add_custom_target(${t}_build DEPENDS ${PEERS_OUT}/${t})
      list(APPEND PEER_TARGETS ${t}_build)
    endforeach()
  endforeach()
  message(STATUS "bench peers: Verilator (${VERILATOR_EXECUTABLE})")
else()
  message(STATUS "bench peers: no Verilator (apt-get install verilator)")
endif()

# SystemC: SC_METHODs over sc_signal, one module per component.
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(SYSTEMC QUIET IMPORTED_TARGET systemc)
endif()
if(SYSTEMC_FOUND)
  foreach(id ${PEER_SCHEMATICS})
    peer_program(peer_${id}_systemc systemc_${id}.cpp)
    target_link_libraries(peer_${id}_systemc PRIVATE PkgConfig::SYSTEMC)
    # Debian builds libsystemc as C++17, and SystemC checks the API version
    # (sc_api_version_2_3_4_cxx201703L) at link time.
    set_target_properties(peer_${id}_systemc PROPERTIES CXX_STANDARD 17)
  endforeach()
  message(STATUS "bench peers: SystemC ${SYSTEMC_VERSION}")
else()
  message(STATUS "bench peers: no SystemC (apt-get install libsystemc-dev)")
endif()

# `cmake --build build --target peers` builds every peer found.
add_custom_target(peers)
add_dependencies(peers ${PEER_TARGETS})

# The engines found here, for `hwsim bench` to name what is missing: a build
# step, a fresh configure, or a package.
set(found handwritten)
if(IVERILOG_EXECUTABLE AND VVP_EXECUTABLE)
  list(APPEND found icarus)
endif()
if(VERILATOR_EXECUTABLE)
  list(APPEND found verilator)
endif()
if(SYSTEMC_FOUND)
  list(APPEND found systemc)
endif()
string(REPLACE ";" "," found "${found}")
set(HWSIM_PEERS_CONFIGURED "${found}" PARENT_SCOPE)
