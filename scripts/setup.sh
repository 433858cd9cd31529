#!/usr/bin/env bash
# Sets up a fresh Debian machine for hwsim and runs the main job or the tests.
#   scripts/setup.sh run    install what is missing, build (Release), render the default scene
#   scripts/setup.sh test   install what is missing (and iverilog, verilator, yosys for the
#                           Verilog library's tests, nextpnr-ice40 for synthesis's, clang
#                           and libFuzzer for the fuzzing, clang-format for the layout
#                           check), build, run the test suite,
#                           then the suite again under AddressSanitizer + UBSan, then a
#                           minute of fuzzing per target (scripts/fuzz.sh)
#   scripts/setup.sh bench  install what is missing and the bench's peers (verilator,
#                           iverilog, libsystemc-dev), build, run `hwsim bench`
#                           (docs/PERFORMANCE.md); extra arguments go to it (--quick, --json)
#   scripts/setup.sh synth  install what is missing and the synthesis tools (yosys,
#                           nextpnr-ice40), build, run `hwsim synth-verilog` with the extra
#                           arguments (default: the library's multiplier on the iCE40 HX8K)
set -euo pipefail
cd "$(dirname "$0")/.."
mode=${1:-run}
case "$mode" in run|test|bench|synth) ;; *) echo "usage: scripts/setup.sh run|test|bench|synth [hwsim bench or synth-verilog options]" >&2; exit 2 ;; esac

packages="cmake g++ make pkg-config libfmt-dev libcli11-dev libglm-dev libopenimageio-dev libpng-dev doctest-dev
  nlohmann-json3-dev libtomlplusplus-dev libtinyobjloader-dev libedit-dev gtkwave xvfb xauth graphviz librsvg2-bin"
# The bench's peers: the same schematics under Verilator, Icarus and SystemC.
if [ "$mode" = bench ]; then packages="$packages verilator iverilog libsystemc-dev"; fi
# The tests prove the Verilog library (blocks/primitives/verilog) against the
# primitives under Icarus, lint it with Verilator and synthesise it with Yosys;
# synthesis's own tests place and route a small block with nextpnr-ice40; the
# test command's fuzzing (scripts/fuzz.sh) needs clang's libFuzzer, and its
# layout check (scripts/format.sh --check) clang-format 14.
if [ "$mode" = test ]; then packages="$packages iverilog verilator yosys nextpnr-ice40 clang clang-format libclang-rt-14-dev libfuzzer-14-dev"; fi
# `hwsim synth-verilog` runs Yosys and, for the iCE40 targets, nextpnr-ice40.
if [ "$mode" = synth ]; then packages="$packages yosys nextpnr-ice40"; fi
missing=""
for p in $packages; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="$missing $p"
done
if [ -n "$missing" ]; then
  sudo=""
  [ "$(id -u)" -ne 0 ] && sudo=sudo
  echo "installing:$missing"
  $sudo apt-get update -qq
  $sudo env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq $missing
fi

jobs=$(nproc)
# ccache, where the machine has it, for rebuilds (a fresh machine has none).
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release "${launcher[@]}" >/dev/null
# The main job and synthesis need the tool alone; the tests and the bench build everything.
if [ "$mode" = run ] || [ "$mode" = synth ]; then cmake --build build -j"$jobs" --target hwsim; else cmake --build build -j"$jobs"; fi

if [ "$mode" = bench ]; then
  shift
  cmake --build build -j"$jobs" --target peers
  ./build/hwsim bench "$@"
  exit 0
fi

if [ "$mode" = synth ]; then
  shift
  if [ $# -eq 0 ]; then
    set -- blocks/primitives/verilog/*.v --top multiplier --target ice40-hx8k
  fi
  ./build/hwsim synth-verilog "$@"
  exit 0
fi

if [ "$mode" = run ]; then
  # The main job: the default scene through the simulated Fig. 4.10 subsystem
  # (images and report into out/, a VCD of the brightest highlight into
  # waveforms/), then the arccos block of Fig. 3.3 with its waveform.
  ./build/hwsim render
  mkdir -p waveforms
  ./build/hwsim run fig3_3 --in x=0.3 --vcd waveforms/fig3_3.vcd --vcd-real
  exit 0
fi

(cd build && ctest --output-on-failure -j"$jobs")
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Debug -DHWSIM_SANITIZE=ON -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g" "${launcher[@]}" >/dev/null
cmake --build build-asan -j"$jobs"
(cd build-asan && ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 ctest --output-on-failure -j"$jobs")
# A minute of fuzzing per reader of hostile text (a clang build in build-fuzz).
scripts/fuzz.sh 60
