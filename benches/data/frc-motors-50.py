#!/usr/bin/env python3
"""Writes benches/data/frc-motors-50.json (issue 23, target 4): the six motors
of problems/catalogues/frc-motors.json at 6, 8, 10 and 12 V, each with a
continuous (thermal) rating at 20 A and at 30 A, and the two Krakens at 12 V
rated at 40 A too: 6 x 4 x 2 + 2 = 50 motors.

A motor at voltage V follows the DC-motor model of the 12 V datasheet
(src/catalogue/): the winding resistance R = 12 / stall_current_12, the
torque constant k_t = stall_torque_12 / (stall_current_12 - free_current) and
the free current (friction and iron losses) stay; so

    stall_current(V)  = V / R
    stall_torque(V)   = k_t (stall_current(V) - free_current)
    free_speed_rpm(V) = free_speed_rpm_12 (V - R free_current) / (12 - R free_current)
    continuous_torque = k_t (I_c - free_current),  I_c = 20, 30 (40) A

and rotor inertia and mass are the 12 V motor's. Rounding could make k_t
computed back from a lower voltage's figures exceed the 12 V one in its last
bits (and a JSON reader may round a number differently by one bit); such a
stall torque is lowered by ulps until its k_t is below the 12 V one by
1e-15 relative, so that a motor at a higher voltage or a larger rating is at
least as strong in every figure (the dominance the motor choice uses,
src/optimize/bounded.rs).

Run from the repository root: python3 benches/data/frc-motors-50.py
"""
import json
import math

VOLTAGES = [6.0, 8.0, 10.0, 12.0]
RATINGS = [20.0, 30.0]
EXTRA_40 = {"Kraken X60", "Kraken X60 FOC"}

with open("problems/catalogues/frc-motors.json") as f:
    shipped = json.load(f)["motors"]

motors = []
for m in shipped:
    i_s12, i_f, t_s12 = m["stall_current"], m["free_current"], m["stall_torque"]
    kt = t_s12 / (i_s12 - i_f)
    res = 12.0 / i_s12
    for v in VOLTAGES:
        if v == 12.0:
            i_s, t_s, n_free = i_s12, t_s12, m["free_speed_rpm"]
        else:
            i_s = v / res
            t_s = kt * (i_s - i_f)
            while t_s / (i_s - i_f) > kt * (1.0 - 1e-15):
                t_s = math.nextafter(t_s, 0.0)
            n_free = m["free_speed_rpm"] * (v - res * i_f) / (12.0 - res * i_f)
        ratings = RATINGS + ([40.0] if v == 12.0 and m["name"] in EXTRA_40 else [])
        for i_c in ratings:
            e = {
                "name": f"{m['name']} {v:g} V {i_c:g} A",
                "free_speed_rpm": n_free,
                "stall_torque": t_s,
                "stall_current": i_s,
                "free_current": i_f,
                "voltage": v,
                "continuous_torque": kt * (i_c - i_f),
            }
            for k in ["rotor_inertia", "mass"]:
                if k in m:
                    e[k] = m[k]
            e["source"] = (
                f"{m['name']} of problems/catalogues/frc-motors.json at {v:g} V "
                f"(DC-motor model: R and k_t of the 12 V datasheet), rated at {i_c:g} A "
                "continuous; a benchmark fixture (benches/data/frc-motors-50.py), not a datasheet"
            )
            motors.append(e)

assert len(motors) == 50, len(motors)
doc = {
    "description": "Benchmark fixture of issue 23 (written by benches/data/frc-motors-50.py): "
    "the six motors of problems/catalogues/frc-motors.json at 6, 8, 10 and 12 V, each rated "
    "(continuous_torque) at 20 A and 30 A continuous, the two Krakens at 12 V at 40 A too; "
    "derived by the DC-motor model from the 12 V datasheets (rotor inertias the shipped estimates).",
    "motors": motors,
}
with open("benches/data/frc-motors-50.json", "w") as f:
    json.dump(doc, f, indent=2)
    f.write("\n")
