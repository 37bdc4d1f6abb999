#!/usr/bin/env bash
# Regenerates this study from the repository root:
#   bash results/physical-vs-thesis/run.sh
# The thesis's four-wheel design space (b, r free; same sizing, motors, gears
# and constraints) optimised under both models, the thesis-model optimum
# re-evaluated under the physical model, and b swept under both.
set -euo pipefail
cd "$(dirname "$0")/../.."
out=results/physical-vs-thesis
bin="cargo run --release -q --"
$bin optimize problems/thesis-four-wheel.json --out "$out/thesis-model" --quiet
$bin optimize problems/thesis-four-wheel-physical.json --out "$out/physical-model" --quiet
# The two optima and the thesis's own design point, each under both models.
python3 - "$out" <<'PY'
import json, sys
out = sys.argv[1]
phys = json.load(open("problems/thesis-four-wheel-physical.json"))
thes = json.load(open("problems/thesis-four-wheel.json"))
best = json.load(open(f"{out}/thesis-model/result.json"))["design"]
for name, src, b, r in [
    ("thesis-optimum-physical", phys, best["b"], best["r"]),
    ("thesis-design-physical", phys, 0.02, 0.0625),
    ("thesis-design-thesis", thes, 0.02, 0.0625),
]:
    d = dict(src)
    d = {k: v for k, v in d.items() if k not in ("variables", "solver")}
    d["name"] = name
    d["design"] = dict(d["design"], b=b, r=r)
    json.dump(d, open(f"{out}/{name}.json", "w"), indent=2)
    open(f"{out}/{name}.json", "a").write("\n")
PY
for f in thesis-optimum-physical thesis-design-physical thesis-design-thesis; do
  $bin evaluate "$out/$f.json" --json > "$out/$f.evaluation.json"
done
r=$(python3 -c "import json; print(json.load(open('$out/thesis-model/result.json'))['design']['r'])")
python3 - "$out" "$r" <<'PY'
import json, sys
out, r = sys.argv[1], float(sys.argv[2])
for src, name in [("problems/thesis-four-wheel.json", "sweep-thesis"), ("problems/thesis-four-wheel-physical.json", "sweep-physical")]:
    d = json.load(open(src))
    d = {k: v for k, v in d.items() if k not in ("variables", "solver")}
    d["name"] = name
    d["design"]["r"] = r
    if "m3" in d["design"]:
        d["design"]["m3"] = 50.0
    json.dump(d, open(f"{out}/{name}.design.json", "w"), indent=2)
PY
$bin sweep "$out/sweep-thesis.design.json" --x b:0.01:0.1:46 --metric kappa_max --out "$out/sweep-thesis" --quiet
$bin sweep "$out/sweep-physical.design.json" --x b:0.01:0.1:46 --metric kappa_max --out "$out/sweep-physical" --quiet
$bin compare "$out/thesis-model/result.json" "$out/physical-model/result.json" \
  "$out/thesis-optimum-physical.json" "$out/thesis-design-thesis.json" "$out/thesis-design-physical.json" \
  --format md > "$out/compare.md"
