#!/usr/bin/env python3
"""Engine checks of `isocaster export` (SPEC 12), in MuJoCo and Pinocchio.

For the shipped physical problems and random physical designs (2 to 7
casters, off-centre centres of mass, rotors on the chassis and on the fork,
couplings, non-polar placements, hostile rotor names), this script calls the
built binary (`target/release/isocaster export` and `evaluate --json`) and
checks, without any of SPEC 7's formulas:

1. Lambda_aug: with the contact sites' horizontal velocities zero
   (mj_jacSite), the equality constraints held (their Jacobian rows) and the
   chassis moving in the plane, the joint velocities are N x_dot; N is the
   numerical solution of those constraints, M comes from mj_fullM, and
   N^T M N must equal evaluate's `lambda_aug` at several steering
   configurations (the worst sample and random ones) to 1e-9 relative.
2. linear_min: the actuators' generalized forces at their control limits
   (MuJoCo's own actuator moments) mapped by N^T are the wrenches of SPEC 8;
   through Lambda^-1 they are the zonotope's generators, whose faces give
   linear_min over the objective's steering samples; it must equal
   evaluate's `acceleration.linear_min` to 1e-9 relative.
3. scene.xml stepped 2 s with zero controls (N >= 3, the centre of mass at
   least 1 cm inside the contact hull): the base stays upright and at rest
   (speed < 1e-3 m/s).
4. Rotor-free designs: the URDF loaded by Pinocchio with a free-flyer root
   (CRBA, frame Jacobians) gives N^T M N = Lambda_aug to 1e-9.

Run from the repository root after `cargo build --release`:
    python tests/engines/check_exports.py [--designs N] [--seed S]
Exit 0 when every check passes; prints the largest relative errors.
"""

import argparse
import itertools
import json
import math
import os
import subprocess
import sys
import tempfile

import numpy as np
import mujoco
import pinocchio as pin

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BIN = os.path.join(ROOT, "target", "release", "isocaster")
TOL = 1e-9
SHIPPED = [

    "problems/xr4000.json",
    "problems/xr4000-no-rotors.json",
    "problems/tidybot-class.json",
    "problems/thesis-four-wheel-physical.json",
    "problems/gear-ratio.json",
    "problems/tidybot-motor-choice.json",
]


def run(args):
    p = subprocess.run([BIN, *args], capture_output=True, text=True)
    if p.returncode != 0:
        raise RuntimeError(f"isocaster {' '.join(args)} exited {p.returncode}: {p.stderr.strip()}")
    return p.stdout


def evaluate(path, configs):
    args = ["evaluate", path, "--json"]
    for phis in configs:
        args.append("--steering-deg=" + ",".join(repr(math.degrees(x)) for x in phis))
    return json.loads(run(args))


def rel_err(a, b):
    a, b = np.asarray(a, float), np.asarray(b, float)
    return float(np.abs(a - b).max() / max(np.abs(b).max(), 1e-300))


# ----------------------------------------------------------------- MuJoCo --


class Mj:
    """The exported base (no floor): configuration, mass matrix, N."""

    def __init__(self, xml, n):
        self.m = mujoco.MjModel.from_xml_path(xml)
        self.m.opt.jacobian = mujoco.mjtJacobian.mjJAC_DENSE
        self.d = mujoco.MjData(self.m)
        self.n = n
        jid = lambda name: mujoco.mj_name2id(self.m, mujoco.mjtObj.mjOBJ_JOINT, name)
        self.steer = [self.m.jnt_qposadr[jid(f"caster{i}_steer")] for i in range(1, n + 1)]
        self.sites = [
            mujoco.mj_name2id(self.m, mujoco.mjtObj.mjOBJ_SITE, f"caster{i}_contact")
            for i in range(1, n + 1)
        ]
        free = jid("chassis")
        assert self.m.jnt_type[free] == mujoco.mjtJoint.mjJNT_FREE
        self.v0 = self.m.jnt_dofadr[free]

    def configure(self, phis):
        m, d = self.m, self.d
        d.qpos[:] = m.qpos0
        d.qvel[:] = 0
        d.ctrl[:] = 0
        for a, phi in zip(self.steer, phis):
            d.qpos[a] = phi
        mujoco.mj_forward(m, d)

    def mass_matrix(self):
        M = np.zeros((self.m.nv, self.m.nv))
        if hasattr(self.d, "qM"):  # MuJoCo 3: mj_fullM(m, dst, qM)
            mujoco.mj_fullM(self.m, M, self.d.qM)
        else:  # MuJoCo 4: mj_fullM(m, d, dst)
            mujoco.mj_fullM(self.m, self.d, M)
        return M

    def null_space(self):
        """N (nv x 3): joint velocities of the base twists (v_x, v_y, theta_dot)."""
        m, d = self.m, self.d
        nv = m.nv
        rows = []
        for s in self.sites:
            jacp = np.zeros((3, nv))
            mujoco.mj_jacSite(m, d, jacp, None, s)
            rows += [jacp[0], jacp[1]]
        eq = d.efc_type == mujoco.mjtConstraint.mjCNSTR_EQUALITY
        efc_j = np.asarray(d.efc_J).reshape(-1, nv)[: d.nefc]
        rows += list(efc_j[eq[: d.nefc]])
        v0 = self.v0
        for k in (2, 3, 4):  # vertical, roll, pitch of the free joint
            e = np.zeros(nv)
            e[v0 + k] = 1
            rows.append(e)
        c = np.array(rows)
        s = np.zeros((3, nv))
        s[0, v0], s[1, v0 + 1], s[2, v0 + 5] = 1, 1, 1
        a = np.vstack([c, s])
        assert a.shape == (nv, nv), f"{a.shape} constraints for {nv} velocities"
        rhs = np.vstack([np.zeros((c.shape[0], 3)), np.eye(3)])
        nmat = np.linalg.solve(a, rhs)
        assert np.abs(c @ nmat).max() < 1e-10
        return nmat

    def lambda_aug(self, phis):
        self.configure(phis)
        nmat = self.null_space()
        return nmat.T @ self.mass_matrix() @ nmat, nmat

    def actuator_forces(self):
        """Generalized forces of each actuator at the top of its control range."""
        m, d = self.m, self.d
        out = []
        for j in range(m.nu):
            assert m.actuator_ctrllimited[j]
            lo, hi = m.actuator_ctrlrange[j]
            assert lo == -hi and hi > 0
            d.ctrl[:] = 0
            d.ctrl[j] = hi
            mujoco.mj_fwdActuation(m, d)
            out.append(d.qfrc_actuator.copy())
        d.ctrl[:] = 0
        return out


def faces_linear_min(gens):
    """SPEC 8's linear_min from the generators, literally (PARALLEL/SPAN eps as SPEC 8's code)."""
    g = np.array(gens)
    amax = np.linalg.norm(g, axis=1).max()
    best, dmax = math.inf, 0.0
    for j, l in itertools.combinations(range(len(g)), 2):
        nvec = np.cross(g[j], g[l])
        if np.linalg.norm(nvec) <= 1e-12 * np.linalg.norm(g[j]) * np.linalg.norm(g[l]):
            continue
        dj = np.abs(g @ nvec).sum()
        dmax = max(dmax, dj)
        den = math.hypot(nvec[0], nvec[1])
        if den > 0:
            best = min(best, dj / den)
    return best if dmax > 1e-12 * amax**3 else 0.0


def sample_phis(betas, k, samples, steering):
    a = 2 * math.pi * k / samples
    return [a - b if steering == "heading" else a for b in betas]


def mujoco_linear_min(mj, betas, samples, steering):
    worst = math.inf
    for k in range(samples):
        lam, nmat = mj.lambda_aug(sample_phis(betas, k, samples, steering))
        li = np.linalg.inv(lam)
        gens = [li @ (nmat.T @ f) for f in mj.actuator_forces()]
        worst = min(worst, faces_linear_min(gens))
    return worst


def hull_margin(points, c):
    """Signed distance from c to the nearest edge of the convex hull of points (negative outside)."""
    pts = sorted(set(map(tuple, points)))
    if len(pts) < 3:
        return -math.inf

    def cross(o, a, b):
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])

    lower, upper = [], []
    for p in pts:
        while len(lower) >= 2 and cross(lower[-2], lower[-1], p) <= 0:
            lower.pop()
        lower.append(p)
    for p in reversed(pts):
        while len(upper) >= 2 and cross(upper[-2], upper[-1], p) <= 0:
            upper.pop()
        upper.append(p)
    hull = lower[:-1] + upper[:-1]
    d = math.inf
    for a, b in zip(hull, hull[1:] + hull[:1]):
        ex, ey = b[0] - a[0], b[1] - a[1]
        d = min(d, (ex * (c[1] - a[1]) - ey * (c[0] - a[0])) / math.hypot(ex, ey))
    return d


def step_scene(scene, n):
    m = mujoco.MjModel.from_xml_path(scene)
    d = mujoco.MjData(m)
    mujoco.mj_forward(m, d)
    steps = int(round(2.0 / m.opt.timestep))
    for _ in range(steps):
        mujoco.mj_step(m, d)
    body = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, "chassis")
    rot = d.xmat[body].reshape(3, 3)
    up = rot[2, 2]
    # The chassis's speed: the larger of its centre of mass's and of its
    # base centre's (the free joint's origin).
    v0 = d.qvel[0:3]
    w = rot @ d.qvel[3:6]
    v_com = v0 + np.cross(w, d.xipos[body] - d.xpos[body])
    return up, max(np.linalg.norm(v0), np.linalg.norm(v_com))


# -------------------------------------------------------------- Pinocchio --


def pinocchio_lambda(urdf, n, phis):
    model = pin.buildModelFromUrdf(urdf, pin.JointModelFreeFlyer())
    data = model.createData()
    q = pin.neutral(model)
    for i, phi in enumerate(phis, 1):
        j = model.joints[model.getJointId(f"caster{i}_steer")]
        q[j.idx_q], q[j.idx_q + 1] = math.cos(phi), math.sin(phi)
    M = pin.crba(model, data, q)
    M = np.triu(M) + np.triu(M, 1).T
    pin.computeJointJacobians(model, data, q)
    pin.updateFramePlacements(model, data)
    rows = []
    for i in range(1, n + 1):
        jac = pin.getFrameJacobian(
            model, data, model.getFrameId(f"caster{i}_contact", pin.FrameType.BODY), pin.LOCAL_WORLD_ALIGNED
        )
        rows += [jac[0], jac[1]]
    nv = model.nv
    for k in (2, 3, 4):
        e = np.zeros(nv)
        e[k] = 1
        rows.append(e)
    s = np.zeros((3, nv))
    s[0, 0], s[1, 1], s[2, 5] = 1, 1, 1
    a = np.vstack([np.array(rows), s])
    assert a.shape == (nv, nv)
    nmat = np.linalg.solve(a, np.vstack([np.zeros((len(rows), 3)), np.eye(3)]))
    return nmat.T @ M @ nmat


# ---------------------------------------------------------- random designs --


def random_design(rng, idx):
    n = int(rng.integers(2, 8))
    # Non-polar but spread: polar angles with jitter.
    base = np.arange(n) * 360.0 / n + rng.uniform(-15, 15, n)
    b, r = rng.uniform(0.012, 0.06), rng.uniform(0.03, 0.08)
    names = ["idler", "Hub <&\"'> gear", "idler", "ROTOR-ß", ""]
    rotors = []
    for k in range(int(rng.integers(0, 4))):
        rotors.append(
            {
                "name": names[int(rng.integers(0, len(names)))],
                "inertia": float(rng.uniform(1e-5, 6e-4)),
                "steer": float(rng.uniform(-4, 4)),
                "wheel": float(rng.uniform(-5, 5)),
                "chassis": float(rng.integers(0, 2)),
            }
        )
    coupling = float(rng.choice([0.0, rng.uniform(-4, 4)]))

    def motor(peak):
        m = {
            "rated_torque": peak,
            "peak_torque": peak,
            "max_speed_rpm": 6000,
            "rotor_inertia": float(rng.uniform(1e-5, 9e-5)),
        }
        mount = rng.choice(["chassis", "fork", "default"])
        if mount != "default":
            m["mount"] = str(mount)
        return m

    d = {
        "name": f"Random Base #{idx}",
        "model": "physical",
        "wheels": {"count": n, "placement": {"angles_deg": [float(x) for x in base]}},
        "design": {
            "b": b,
            "r": r,
            "h": float(rng.uniform(0.18, 0.4)),
            "t": float(rng.uniform(0.02, 0.04)),
            "m1": float(rng.uniform(0.2, 2.0)),
            "m2": float(rng.uniform(0.5, 4.0)),
        },
        "physical": {
            "chassis": {
                "mass": float(rng.uniform(15, 80)),
                "yaw_inertia": float(rng.uniform(0.5, 6)),
                "com": [float(rng.uniform(-0.03, 0.03)), float(rng.uniform(-0.03, 0.03))],
                "com_height": float(rng.uniform(0.1, 0.4)),
            },
            "fork": {
                "com_offset": float(rng.uniform(-0.01, b)),
                "yaw_inertia": float(rng.uniform(5e-4, 5e-3)),
            },
            "wheel": {
                "spin_inertia": float(rng.uniform(2e-4, 3e-3)),
                "yaw_inertia": float(rng.uniform(1e-4, 2e-3)),
            },
            "rotors": rotors,
        },
        "objective": {"metric": "translational", "steering": str(rng.choice(["heading", "common"])), "samples": 24},
        "sizing": {
            "payload": 0.0,
            "drive": {
                "rolling_coefficient": 0.02,
                "v_max": 1.0,
                "stages": [float(rng.uniform(4, 20))],
                "efficiency": float(rng.uniform(0.6, 1.0)),
                "coupling": coupling,
                "motor": motor(float(rng.uniform(0.2, 1.5))),
            },
            "steer": {
                "friction_coefficient": float(rng.uniform(0.5, 1.0)),
                "turn_rate": 1.0,
                "stages": [float(rng.uniform(5, 60))],
                "efficiency": float(rng.uniform(0.6, 1.0)),
                "motor": motor(float(rng.uniform(0.2, 1.5))),
            },
        },
    }
    if not rotors:
        del d["physical"]["rotors"]
    return d


def rotor_free(design):
    d = json.loads(json.dumps(design))
    d["name"] = d["name"] + " no rotors"
    d["physical"].pop("rotors", None)
    for m in ("drive", "steer"):
        d["sizing"][m]["motor"].pop("rotor_inertia", None)
    return d


# ------------------------------------------------------------------ checks --


def check(path, tmp, rng, stats, urdf_too):
    out = os.path.join(tmp, os.path.basename(path) + ".out")
    run(["export", path, "-o", out, "--quiet"])
    ev0 = evaluate(path, [])
    betas = [math.radians(a) for a in ev0["wheels"]["angles_deg"]]
    n = len(betas)
    configs = [list(rng.uniform(-math.pi, math.pi, n)) for _ in range(4)]
    ev = evaluate(path, configs)
    xml = [f for f in os.listdir(out) if f.endswith(".xml") and f != "scene.xml"]
    assert len(xml) == 1, xml
    mj = Mj(os.path.join(out, xml[0]), n)
    for at in [ev["lambda_aug"]["worst"], *ev["lambda_aug"]["at"]]:
        lam, _ = mj.lambda_aug(at["phi_rad"])
        e = rel_err(lam, at["matrix"])
        stats["lambda_mujoco"] = max(stats["lambda_mujoco"], e)
        assert e < TOL, f"{path}: MuJoCo N^T M N vs Lambda_aug at {at['phi_rad']}: {e:.3g}"
    acc = ev.get("acceleration")
    if acc is not None and mj.m.nu == 2 * n:
        samples = len(ev["metrics"]["samples"])
        lm = mujoco_linear_min(mj, betas, samples, ev["metrics"]["steering"])
        e = rel_err(lm, acc["linear_min"])
        stats["linear_min"] = max(stats["linear_min"], e)
        assert e < TOL, f"{path}: linear_min MuJoCo {lm} vs evaluate {acc['linear_min']}: {e:.3g}"
    # Scene at rest, where the base stands on three or more wheels with its
    # centre of mass 1 cm inside the contact hull.
    design = json.load(open(path))
    p = ev["design"]
    com = design["physical"]["chassis"].get("com", [0.0, 0.0])
    contacts = []
    for beta in betas:
        axis = (-p["h"] * math.cos(beta), p["h"] * math.sin(beta))
        contacts.append((axis[0] - p["b"] * math.cos(beta), axis[1] + p["b"] * math.sin(beta)))
    if n >= 3 and hull_margin(contacts, com) >= 0.01:
        up, speed = step_scene(os.path.join(out, "scene.xml"), n)
        stats["scene_speed"] = max(stats["scene_speed"], speed)
        stats["scene_tilt"] = max(stats["scene_tilt"], 1 - up)
        stats["scenes"] += 1
        assert up > math.cos(math.radians(1)), f"{path}: tilted after 2 s ({up})"
        assert speed < 1e-3, f"{path}: moving after 2 s ({speed} m/s)"
    if urdf_too:
        run(["export", path, "--format", "urdf", "-o", out, "--quiet"])
        urdf = [f for f in os.listdir(out) if f.endswith(".urdf")][0]
        for at in [ev["lambda_aug"]["worst"], *ev["lambda_aug"]["at"]]:
            lam = pinocchio_lambda(os.path.join(out, urdf), n, at["phi_rad"])
            e = rel_err(lam, at["matrix"])
            stats["lambda_pinocchio"] = max(stats["lambda_pinocchio"], e)
            assert e < TOL, f"{path}: Pinocchio N^T M N vs Lambda_aug: {e:.3g}"
        stats["urdf"] += 1
    stats["files"] += 1


def has_rotors(path):
    d = json.load(open(path))
    if d.get("physical", {}).get("rotors"):
        return True
    s = d.get("sizing") or {}
    for m in ("drive", "steer"):
        motor = (s.get(m) or {}).get("motor") or {}
        if motor.get("rotor_inertia") or motor.get("catalogue") or motor.get("datasheet"):
            return True
    return False


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--designs", type=int, default=24, help="random designs (default 24)")
    ap.add_argument("--seed", type=int, default=20261218)
    a = ap.parse_args()
    if not os.path.exists(BIN):
        sys.exit(f"{BIN} missing: run cargo build --release first")
    rng = np.random.default_rng(a.seed)
    stats = dict(lambda_mujoco=0.0, linear_min=0.0, lambda_pinocchio=0.0,
                 scene_speed=0.0, scene_tilt=0.0, scenes=0, urdf=0, files=0)
    failures = []
    with tempfile.TemporaryDirectory() as tmp:
        cases = [(os.path.join(ROOT, f), None) for f in SHIPPED if os.path.exists(os.path.join(ROOT, f))]
        for k in range(a.designs):
            d = random_design(rng, k)
            cases.append((None, d))
            if k % 3 == 0:
                cases.append((None, rotor_free(d)))
        for k, (path, design) in enumerate(cases):
            if design is not None:
                path = os.path.join(tmp, f"design-{k:03d}.json")
                with open(path, "w") as f:
                    json.dump(design, f)
            try:
                check(path, tmp, rng, stats, urdf_too=not has_rotors(path))
            except (AssertionError, RuntimeError) as e:
                import traceback
                where = traceback.extract_tb(e.__traceback__)[-1]
                failures.append(f"{os.path.basename(path)}: {e} (line {where.lineno}: {where.line})")
    print(
        f"checked {stats['files']} exports ({stats['urdf']} URDF in Pinocchio, "
        f"{stats['scenes']} scenes stepped 2 s)"
    )
    print(f"  Lambda_aug, MuJoCo N^T M N:     max relative error {stats['lambda_mujoco']:.3g}")
    print(f"  linear_min, MuJoCo actuators:   max relative error {stats['linear_min']:.3g}")
    print(f"  Lambda_aug, Pinocchio URDF:     max relative error {stats['lambda_pinocchio']:.3g}")
    print(f"  scene after 2 s: largest chassis speed {stats['scene_speed']:.3g} m/s, "
          f"largest tilt 1 - cos = {stats['scene_tilt']:.3g}")
    for f in failures:
        print("FAILED", f)
    print(f"engines: {len(cases) - len(failures)} passed, {len(failures)} failed")
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
