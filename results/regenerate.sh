#!/usr/bin/env bash
# Regenerates every committed result from the repository root:
#   bash results/regenerate.sh
# Each optimisation result from its problem file, the Pareto front, the
# thesis reproduction and the physical-versus-thesis study. Deterministic:
# the same tree gives the same files (the wall times aside).
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --release -q
bin=target/release/isocaster
for dir in results/*/; do
  name=$(basename "$dir")
  if [ -f "problems/$name.json" ] && [ -f "$dir/result.json" ]; then
    echo "optimize $name"
    "$bin" optimize "problems/$name.json" --out "$dir" --quiet
  fi
done
echo "pareto pareto-isotropy-torque"
"$bin" pareto problems/pareto-isotropy-torque.json --objectives translational,motor_torque \
  --out results/pareto-isotropy-torque --quiet
echo "reproduce"
"$bin" reproduce --out results/thesis --quiet
echo "physical-vs-thesis"
bash results/physical-vs-thesis/run.sh
