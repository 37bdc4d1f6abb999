#!/usr/bin/env python3
"""The speed targets of the objective as ratios within one criterion run.

    cargo bench --bench objective
    python3 benches/ratios.py            # needs NumPy for the first line

Reads criterion's estimates of the last run (target/criterion/*/new/
estimates.json, the median, which a busy machine disturbs least), times the
vectorised NumPy reference of the same formulas (benches/numpy_reference.py)
and prints every target with its measured ratio.
"""

import json
import pathlib
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
CRITERION = ROOT / "target" / "criterion"


def median_us(name):
    f = CRITERION / name / "new" / "estimates.json"
    if not f.exists():
        sys.exit(f"no estimate for {name}: run `cargo bench --bench objective` first")
    return json.loads(f.read_text())["median"]["point_estimate"] / 1000.0


def main():
    t = {n: median_us(n) for n in [
        "n4_k360_heading_translational",
        "n7_k360_heading_translational_offgrid",
        "n4_k360_heading_full",
        "n4_k360_physical",
        "n4_k360_capability",
        "n4_k360_capability_spec8",
        "candidate_load_cases_1",
        "candidate_load_cases_3",
    ]}
    base = t["n4_k360_heading_translational"]
    rows = []
    try:
        out = subprocess.run(
            [sys.executable, str(ROOT / "benches" / "numpy_reference.py")],
            check=True, capture_output=True, text=True,
        ).stdout
        ref = json.loads(out)["n4_k360_heading_translational"]["seconds"] * 1e6
        rows.append(("NumPy reference / translational N=4", ref / base, ">= 300", ref / base >= 300))
    except (subprocess.CalledProcessError, FileNotFoundError) as e:
        print(f"(NumPy reference not run: {e})", file=sys.stderr)
    rows += [
        ("full / translational", t["n4_k360_heading_full"] / base, "<= 2", t["n4_k360_heading_full"] <= 2 * base),
        ("off-grid N=7 / translational N=4", t["n7_k360_heading_translational_offgrid"] / base,
         f"<= {1.3 * 7 / 4:.3f}", t["n7_k360_heading_translational_offgrid"] <= 1.3 * 7 / 4 * base),
        ("physical / translational", t["n4_k360_physical"] / base, "<= 1.5", t["n4_k360_physical"] <= 1.5 * base),
        # The capability target was set before the at-rest values were
        # added; n4_k360_capability_spec8 measures what it was set for, and
        # the at-rest values have their own target on the next line.
        ("capability w/o at-rest / translational", t["n4_k360_capability_spec8"] / base, "<= 5",
         t["n4_k360_capability_spec8"] <= 5 * base),
        ("capability with at-rest values / without", t["n4_k360_capability"] / t["n4_k360_capability_spec8"],
         "<= 1.5", t["n4_k360_capability"] <= 1.5 * t["n4_k360_capability_spec8"]),
        ("3 load cases / 1 (a whole candidate)", t["candidate_load_cases_3"] / t["candidate_load_cases_1"],
         "<= 3.5", t["candidate_load_cases_3"] <= 3.5 * t["candidate_load_cases_1"]),
    ]
    for name, us in t.items():
        print(f"{name:40} {us:9.3f} us")
    print()
    for name, r, target, ok in rows:
        print(f"{name:40} {r:9.2f}  target {target:8}  {'met' if ok else 'NOT MET'}")
    return 0 if all(ok for *_, ok in rows) else 1


if __name__ == "__main__":
    sys.exit(main())
