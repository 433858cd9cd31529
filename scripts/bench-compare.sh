#!/usr/bin/env bash
# Side-by-side speed of two hwsim binaries: ROUNDS rounds of
#   bench --quick --json --untraced --threads 1 --engines hwsim hwsim-delta hwsim-compiled
# alternating base, new, base, new… (so a burst of load on a shared machine
# falls on both), then per row (schematic, schedule) the median clocks per
# CPU second of each and their ratio, new ÷ base.
#
#   scripts/bench-compare.sh BASE_BIN NEW_BIN [ROUNDS] [OUT_DIR]
#
# ROUNDS defaults to 7; the JSON of every run stays in OUT_DIR (default a
# fresh temporary directory), named base-K.json and new-K.json.
set -euo pipefail

if [[ $# -lt 2 ]]; then
  echo "usage: $0 BASE_BIN NEW_BIN [ROUNDS] [OUT_DIR]" >&2
  exit 2
fi
base=$1 new=$2 rounds=${3:-7} out=${4:-$(mktemp -d /tmp/bench-compare-XXXXXX)}
for b in "$base" "$new"; do
  [[ -x $b ]] || { echo "$0: $b: not an executable" >&2; exit 2; }
done
mkdir -p "$out"

for ((k = 1; k <= rounds; ++k)); do
  for side in base new; do
    bin=$base
    [[ $side == new ]] && bin=$new
    nice -n 10 "$bin" bench --quick --json --untraced --threads 1 \
      --engines hwsim hwsim-delta hwsim-compiled >"$out/$side-$k.json" 2>/dev/null
  done
  echo "round $k/$rounds done" >&2
done

python3 - "$out" "$rounds" <<'EOF'
import json, statistics, sys
out, rounds = sys.argv[1], int(sys.argv[2])
speed = {}  # (schematic, schedule) -> side -> [clocks per CPU second]
order = []
for side in ("base", "new"):
    for k in range(1, rounds + 1):
        with open(f"{out}/{side}-{k}.json") as f:
            for r in json.load(f)["rows"]:
                if r.get("engine") != "hwsim" or r.get("threads") != 1 or r.get("trace") != "off":
                    continue
                key = (r["schematic"], r["scheduling"])
                if key not in speed:
                    speed[key] = {"base": [], "new": []}
                    order.append(key)
                speed[key][side].append(r["clocks"] / r["cpu_s"])
print(f"median of {rounds} alternating rounds, clocks per CPU second (runs in {out})")
print("| schematic | schedule | base | new | new ÷ base |")
print("|---|---|---|---|---|")
for key in order:
    b, n = statistics.median(speed[key]["base"]), statistics.median(speed[key]["new"])
    print(f"| {key[0]} | {key[1]} | {b:.3g} | {n:.3g} | {n / b:.2f}× |")
EOF
