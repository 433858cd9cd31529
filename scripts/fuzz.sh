#!/usr/bin/env bash
# Fuzzes hwsim's readers of hostile text with libFuzzer, under AddressSanitizer
# and UndefinedBehaviorSanitizer (tests/fuzz):
#   scripts/fuzz.sh [SECONDS] [TARGET...]   each target for SECONDS (default 60)
# Targets: scene (the scene reader), obj (OBJ meshes), microprogram (the
# assembler), values (--in and --param), step (a step session's commands). Builds them with clang into
# build-fuzz (HWSIM_FUZZ_BUILD to change), seeds each from the shipped files
# (scenes/, microcode/*.uc, tests/fuzz/seeds) and the kept regressions
# (tests/fuzz/regressions), keeps what it finds new in build-fuzz/corpus, and
# stops at the first crash, hang (10 s), leak or sanitizer report, leaving
# the input in build-fuzz/artifacts: replay it with `build-fuzz/tests/fuzz/
# fuzz_TARGET FILE`, then keep it in tests/fuzz/regressions/TARGET.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
[ $# -gt 0 ] && shift
targets=${*:-scene obj microprogram values step}
build=${HWSIM_FUZZ_BUILD:-build-fuzz}
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)

cmake -S . -B "$build" -DCMAKE_CXX_COMPILER=clang++ -DHWSIM_FUZZ=ON -DBUILD_TESTING=OFF \
  -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-O2 -g" "${launcher[@]}" >/dev/null
cmake --build "$build" -j"$(nproc)" --target fuzz_targets

seeds=$build/seeds
rm -rf "$seeds"
for t in scene obj microprogram values step; do mkdir -p "$seeds/$t" "$build/corpus/$t" "$build/artifacts"; done
copy() { # copy TARGET FILE...: into the target's seeds
  local t=$1; shift
  for f in "$@"; do [ -f "$f" ] && cp "$f" "$seeds/$t/"; done
  return 0
}
copy scene scenes/*.toml tests/fuzz/seeds/scene/* tests/fuzz/regressions/scene/*
copy obj tests/fuzz/seeds/obj/* tests/fuzz/regressions/obj/*
copy values tests/fuzz/seeds/values/* tests/fuzz/regressions/values/*
copy step tests/fuzz/seeds/step/* tests/fuzz/regressions/step/*
copy microprogram tests/fuzz/regressions/microprogram/*
# Each shipped microprogram after the name of the schematic it drives.
for f in microcode/*.uc; do
  id=$(basename "$f" .uc)
  [ "$id" = specular_load ] && id=fig3_6
  { printf '%s\n' "$id"; cat "$f"; } > "$seeds/microprogram/$(basename "$f")"
done

export HWSIM_FUZZ_SEEDS=$PWD/tests/fuzz/seeds
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
printf '%-14s %12s %10s %8s\n' target executions exec/s corpus
for t in $targets; do
  log=$build/fuzz-$t.log
  if ! "$build/tests/fuzz/fuzz_$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=16384 \
      -print_final_stats=1 -artifact_prefix="$build/artifacts/$t-" "$build/corpus/$t" "$seeds/$t" >"$log" 2>&1; then
    tail -40 "$log" >&2
    echo "fuzz_$t found a problem: the input is in $build/artifacts/ (log: $log)" >&2
    exit 1
  fi
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log")
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log")
  printf '%-14s %12s %10s %8s\n' "$t" "$runs" "$rate" "$(ls "$build/corpus/$t" | wc -l)"
done
