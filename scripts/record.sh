#!/usr/bin/env bash
# Records what hwsim produces, so that a restructuring can be checked to
# change no byte of it:
#   scripts/record.sh DIR [HWSIM]     write every output into DIR
#   scripts/record.sh --compare A B   list the files that differ between two recordings
# For every catalogue schematic: `run --json` at its example input and its
# VCD and .gtkw, `run --scheduling compiled` and `delta`, and a fixed sweep's
# JSON; the default render's three PNGs and its report; `claims --json
# --formulas`; `bench --quick` hashes. Wall-clock times and rates are removed
# from the JSON (they differ on every run), nothing else.
set -euo pipefail

if [ "${1:-}" = --compare ]; then
  [ $# -eq 3 ] || { echo "usage: scripts/record.sh --compare A B" >&2; exit 2; }
  if diff -rq "$2" "$3"; then echo "recordings identical: $(find "$2" -type f | wc -l) files"; exit 0; fi
  exit 1
fi
[ $# -ge 1 ] || { echo "usage: scripts/record.sh DIR [HWSIM]" >&2; exit 2; }
root=$(cd "$(dirname "$0")/.." && pwd)
out=$(mkdir -p "$1" && cd "$1" && pwd)
hw=$(realpath "${2:-$root/build/hwsim}")
export HWSIM_CACHE_DIR="$out/.cache"

# Drops the keys whose values are measured times or rates.
strip() {
  /usr/bin/python3 -c '
import json, re, sys
timing = re.compile(r"(^|_)(wall|cpu|time|seconds|per_s|clocks_per_s|clocks_per_cpu_s|pixels_per_s|speedup|scaling|machine|ns|us|ms|s)($|_)|_s$|^time$")
claims = len(sys.argv) > 1  # speed claims: their ratios and verdicts are measured
def clean(x):
    if isinstance(x, dict):
        timed = claims and isinstance(x.get("measured"), dict) and "ratio" in x["measured"]
        return {k: clean(v) for k, v in x.items()
                if not timing.search(k) and not (claims and k.startswith("ratio")) and not (timed and k == "verdict")}
    if isinstance(x, list):
        return [clean(v) for v in x]
    return x
json.dump(clean(json.load(sys.stdin)), sys.stdout, indent=1, sort_keys=True)
print()' "$@"
}

cd "$out"
rm -rf run sweep render claims bench
mkdir -p run sweep render claims bench
ids=$("$hw" list | awk 'NR > 1 {print $1}')
for id in $ids; do
  "$hw" run "$id" --json --vcd "run/$id.vcd" > "run/$id.json"
  "$hw" run "$id" --json --vcd "run/$id-real.vcd" --vcd-real > /dev/null
  "$hw" run "$id" --json --scheduling compiled > "run/$id-compiled.json"
  "$hw" run "$id" --json --scheduling delta > "run/$id-delta.json"
  "$hw" sweep "$id" --samples 64 --seed 7 --json | strip > "sweep/$id.json"
done

(cd render && "$hw" render --json > /dev/null && strip < out/default.json > default.json && rm out/default.json)
"$hw" claims --json --formulas | strip claims > claims/claims.json
"$hw" bench --quick --json --engines hwsim hwsim-compiled hwsim-delta \
  | /usr/bin/python3 -c '
import json, sys
for r in json.load(sys.stdin)["rows"]:
    print(r["schematic"], r["engine"], r.get("scheduling", ""), r["threads"], r["trace"], r["clocks"], r.get("pixels"), r["hash"], r["bit_identical"])' \
  > bench/hashes.txt
# The .gtkw files name their VCD by its absolute path.
find . -name '*.gtkw' -exec sed -i "s|$out/||g" {} +
rm -rf .cache
echo "recorded $(find . -type f | wc -l) files into $out"
