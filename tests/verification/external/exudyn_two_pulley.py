#!/usr/bin/env python3
"""Two-pulley belt drive: vbeltcore's belt-chain dynamics against Exudyn.

A verification run by hand (not part of ctest): the fixed-centre two-pulley
drive of drive_exudyn_two_pulley.yaml (flat contact, mu = 0.3, 4LZ-6A belt
values) at the operating points of exudyn_two_pulley_cases.yaml, computed

  * with vbeltcore: the steady solver (dynamics method steady) and the time
    stepping (method transient), and
  * with Exudyn (https://github.com/jgerstmayr/EXUDYN), an independent open
    multibody code: ANCF cable elements (ObjectANCFCable2D) in frictional
    penalty contact with two rigid pulleys (ObjectContactFrictionCircleCable2D),
    generalized-alpha time integration.

The rest tension of the Exudyn model is matched to vbeltcore's: the pre-strain
of the ANCF belt is set by a secant iteration on Exudyn's static solution so
that its mean mid-span tension at rest equals the one vbeltcore's steady
solver gives for the slow case "rest" (see docs/verification/exudyn_two_pulley.md).

Needs: a vbeltcore build (its Python module on PYTHONPATH) and a Python 3.11
environment with Exudyn and numpy, e.g.

    /usr/bin/python3 -m venv /tmp/exuvenv
    /tmp/exuvenv/bin/pip install exudyn==1.13.6 numpy

Run from the source tree (vbeltcore's side takes about 2 min, each Exudyn
load case 5-7 min of one core):

    PYTHONPATH=build/python nice -n 10 /tmp/exuvenv/bin/python \\
        tests/verification/external/exudyn_two_pulley.py --out /tmp/exudyn_cmp

--part ours|exudyn|table runs one side only (the Exudyn side reads
vbeltcore's results, ours.json, from --out: the rest tension to match) or
only prints the table; --cases m10 runs some Exudyn load cases only (to run
them in parallel processes; written to exudyn_<ids>.json, merged for the
table). --elements, --step, --spectral-radius change the Exudyn model's
resolution (the checks of the verification page, e.g. --part exudyn
--cases m10 --elements 200; written to exudyn_var-*.json, not tabled).
Results: <out>/ours.json, <out>/exudyn*.json; the comparison table is
printed in Markdown.
"""
from __future__ import annotations

import argparse
import json
import math
import os
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
CASES = HERE / "exudyn_two_pulley_cases.yaml"
RUNNING = ["m0", "m5", "m10"]  # case ids of the running comparison, load torques 0, 5, 10 N m


# --------------------------------------------------------------------------
# vbeltcore
# --------------------------------------------------------------------------
def run_ours(out: Path) -> dict:
    import vbeltcore as vb

    table = vb.load_case_table(str(CASES))
    base = vb.read_settings(str(CASES)).dynamics
    drive = vb.load_drive(str(HERE / "drive_exudyn_two_pulley.yaml"))
    res: dict = {"vbeltcore_version": getattr(vb, "__version__", "?"), "git_revision": git_revision(),
                 "cases": {}}
    for case in table.cases:
        entry = {"driving_speed_rad_s": case.driving_speed, "load_torque_Nm": case.load_torque.get("driven", 0.0)}
        methods = ["steady"] if case.id == "rest" else ["steady", "transient"]
        for method in methods:
            o = vb.DynamicsOptions.from_dict(base.to_dict())
            o.method = vb.DynamicsMethod.STEADY if method == "steady" else vb.DynamicsMethod.TRANSIENT
            t0 = time.perf_counter()
            r = vb.solve_steady_running(case, o) if method == "steady" else vb.simulate(case, o)
            wall = time.perf_counter() - t0
            a = r.average
            d = {
                "status": str(r.report.status), "message": r.report.message, "wall_s": wall,
                "span_names": list(r.span_names), "span_tension_N": [float(x) for x in a.span_tension],
                "pulleys": {p.name: {"speed_rad_s": p.speed, "slip": p.slip, "friction_loss_W": p.friction_loss,
                                     "contact_damping_loss_W": p.contact_damping_loss, "torque_Nm": p.torque}
                            for p in a.pulleys},
                "input_power_W": a.input_power, "output_power_W": a.output_power(),
                "axial_damper_loss_W": a.axial_damper_loss, "bending_damper_loss_W": a.bending_damper_loss,
                "energy_residual_W": a.energy_residual, "nodes": int(r.final_state.x.shape[0]),
            }
            if method == "transient":
                h = r.history
                # at rest before the ramp (settle_time): the rest tension of the time stepping
                k = (h.time > 0.5 * o.settle_time) & (h.time < o.settle_time)
                d["rest_span_tension_N"] = [float(x) for x in h.span_tension[:, k].mean(axis=1)]
                d["steps"] = r.report.num_steps
            entry[method] = d
            print(f"ours {case.id} {method}: {d['span_tension_N']} N, {wall:.1f} s", flush=True)
        res["cases"][case.id] = entry
    # the Exudyn model's constants are this drive's
    pul = {q.name: q for q in drive.pulleys}
    b = drive.belt
    assert math.isclose(pul["driving"].radius, R1) and math.isclose(pul["driven"].radius, R2)
    assert math.isclose(pul["driven"].centre[0] - pul["driving"].centre[0], C)
    assert (b.axial_stiffness, b.bending_stiffness, b.linear_density) == (EA, EI, RHO_L)
    assert (b.axial_damping, b.bending_damping, drive.contact.friction_coefficient) == (C_AXIAL, C_BEND, MU)
    assert pul["driven"].inertia == INERTIA
    write_json(out / "ours.json", res)
    return res


def git_revision() -> str:
    try:
        rev = subprocess.run(["git", "-C", str(HERE), "rev-parse", "--short=12", "HEAD"], capture_output=True,
                             text=True, check=True).stdout.strip()
        dirty = subprocess.run(["git", "-C", str(HERE), "status", "--porcelain", "--untracked-files=no"],
                               capture_output=True, text=True, check=True).stdout.strip()
        return rev + ("-dirty" if dirty else "")
    except (OSError, subprocess.CalledProcessError):
        return "unknown"


# --------------------------------------------------------------------------
# Exudyn
# --------------------------------------------------------------------------
# Drive (SI): pitch radii, centre distance, belt (drive_exudyn_two_pulley.yaml)
R1, R2, C = 0.06675, 0.084, 0.7
EA, EI, RHO_L = 8.4e5, 0.08, 0.6
C_AXIAL, C_BEND = 12.0, 1e-4       # belt dampers [N s], [N m^2 s]
MU = 0.3
INERTIA = 0.01                      # pulley inertia [kg m^2]


class ExudynParams:
    """Resolution and contact parameters of the Exudyn model (all SI)."""

    n_elements = 100        # ANCF cable elements (18.7 mm)
    n_segments = 4          # contact segments per element and pulley
    integration = 2         # ANCF useReducedOrderIntegration
    # Contact penalty per metre of belt: the tangent stiffness of vbeltcore's
    # contact law k_c delta^1.5 per node of 17.66 mm at the rest pressure
    # T/r (9.4e7 N/m^2, mean of both pulleys); Exudyn's contactStiffness is
    # per segment: k' times the segment length.
    contact_stiffness_per_length = 9.4e7       # [N/m^2]
    contact_damping_per_length = 1e5           # [N s/m^2] (vbeltcore's c_p per metre, 2.6e6, with a stick spring
    #                                            of 1e9 N/m^2 jammed the run at 600 rpm)
    friction_stiffness_per_length = 1e8        # [N/m^2] stick spring (tension transfer length sqrt(EA/k) = 92 mm)
    friction_damping_per_length = 1e4          # [N s/m^2] stick damper
    step = 1e-4                                # [s]
    spectral_radius = 0.5                      # generalized-alpha rho_inf
    settle = 0.05                              # [s] at rest after the static solution
    ramp = 0.3                                 # [s] quintic smooth step of speed and load
    revolutions = 2.0                          # belt revolutions after the ramp; the last one is averaged
    sample = 1e-3                              # [s] sampling of the span tensions


def smooth_step(x: float) -> float:
    x = min(max(x, 0.0), 1.0)
    return x ** 3 * (10.0 - 15.0 * x + 6.0 * x * x)


def build_exudyn(T_pre: float, omega: float, torque: float, p: ExudynParams):
    """The Exudyn model; returns (mbs, handles). T_pre: ANCF pre-strain tension EA*(-eps0) [N]."""
    import exudyn as exu
    from exudyn.beams import CreateReevingCurve, PointsAndSlopes2ANCFCable2D
    from exudyn.itemInterface import (CoordinateConstraint, MarkerBodyCable2DShape, MarkerBodyRigid,
                                      MarkerNodeCoordinate, MarkerNodeRigid, NodeGenericData, NodePointGround,
                                      NodeRigidBody2D, ObjectANCFCable2D, ObjectContactFrictionCircleCable2D,
                                      ObjectGround, ObjectRigidBody2D, RevoluteJoint2D, SensorNode, SensorObject,
                                      Torque)

    SC = exu.SystemContainer()
    mbs = SC.AddSystem()
    n_el, n_seg = p.n_elements, p.n_segments
    # belt on the tangent path of both pitch circles, equal element lengths
    circles = [[[0, 0], R1, "L"], [[C, 0], R2, "L"], [[0, 0], R1, "L"], [[C, 0], R2, "L"]]
    reeving = CreateReevingCurve(circles, removeLastLine=True, numberOfANCFnodes=n_el + 1)
    length = reeving["totalLength"]
    l_seg = length / n_el / n_seg
    cable = ObjectANCFCable2D(massPerLength=RHO_L, bendingStiffness=EI, axialStiffness=EA,
                              bendingDamping=C_BEND, axialDamping=C_AXIAL, referenceAxialStrain=-T_pre / EA,
                              useReducedOrderIntegration=p.integration)
    nodes_el = PointsAndSlopes2ANCFCable2D(mbs, reeving["ancfPointsSlopes"], reeving["elementLengths"], cable,
                                           firstNodeIsLastNode=True)
    belt_nodes, elements = nodes_el[0], nodes_el[1]
    pts = np.array(reeving["ancfPointsSlopes"])
    ground = mbs.AddObject(ObjectGround())
    n_ground = mbs.AddNode(NodePointGround())
    m_ground = mbs.AddMarker(MarkerNodeCoordinate(nodeNumber=n_ground, coordinate=0))

    def ramp(t):
        return smooth_step((t - p.settle) / p.ramp)

    def driver_speed(mbs_, t, item, offset):   # prescribed driving-pulley speed [rad/s] (counter-clockwise)
        return omega * ramp(t)

    def load(mbs_, t, vector):                 # load torque on the driven pulley, against its rotation
        return [0.0, 0.0, -torque * ramp(t)]

    pulley_nodes, contacts, fixes = [], [], []
    driver = None
    for j, (c, r) in enumerate([((0.0, 0.0), R1), ((C, 0.0), R2)]):
        n = mbs.AddNode(NodeRigidBody2D(referenceCoordinates=[c[0], c[1], 0.0]))
        body = mbs.AddObject(ObjectRigidBody2D(mass=1.0, inertia=INERTIA, nodeNumber=n))
        m_node = mbs.AddMarker(MarkerNodeRigid(nodeNumber=n))
        m_hub = mbs.AddMarker(MarkerBodyRigid(bodyNumber=ground, localPosition=[c[0], c[1], 0.0]))
        mbs.AddObject(RevoluteJoint2D(markerNumbers=[m_hub, m_node]))
        m_rot = mbs.AddMarker(MarkerNodeCoordinate(nodeNumber=n, coordinate=2))
        fixes.append(mbs.AddObject(CoordinateConstraint(markerNumbers=[m_ground, m_rot])))  # static solution only
        if j == 0:
            driver = mbs.AddObject(CoordinateConstraint(markerNumbers=[m_ground, m_rot], velocityLevel=True,
                                                        offsetUserFunction_t=driver_speed))
        else:
            mbs.AddLoad(Torque(markerNumber=m_node, loadVector=[0.0, 0.0, 0.0], loadVectorUserFunction=load))
        # the contact circle is reduced by the sagitta of a segment chord, so that the
        # cable's curve (not its chords) rests on the pitch circle
        r_contact = r - l_seg ** 2 / (8.0 * r)
        for e in elements:
            m_cable = mbs.AddMarker(MarkerBodyCable2DShape(bodyNumber=e, numberOfSegments=n_seg, verticalOffset=0.0))
            data = mbs.AddNode(NodeGenericData(initialCoordinates=[0.1] * n_seg + [-2] * n_seg + [0] * n_seg,
                                               numberOfDataCoordinates=3 * n_seg))
            contacts.append(mbs.AddObject(ObjectContactFrictionCircleCable2D(
                markerNumbers=[m_node, m_cable], nodeNumber=data, numberOfContactSegments=n_seg,
                contactStiffness=p.contact_stiffness_per_length * l_seg,
                contactDamping=p.contact_damping_per_length * l_seg,
                frictionVelocityPenalty=p.friction_damping_per_length * l_seg,
                frictionStiffness=p.friction_stiffness_per_length * l_seg,
                frictionCoefficient=MU, circleRadius=r_contact)))
        pulley_nodes.append(n)
    # the belt's free sliding round the pulleys is the one zero-stiffness mode of the
    # frictionless static problem: one node at the top mid-span is held in x there
    i_mid = int(np.argmin(np.hypot(pts[:, 0] - C / 2, pts[:, 1] - R1)))
    m_mid = mbs.AddMarker(MarkerNodeCoordinate(nodeNumber=belt_nodes[i_mid], coordinate=0))
    fixes.append(mbs.AddObject(CoordinateConstraint(markerNumbers=[m_ground, m_mid])))
    s_speed = mbs.AddSensor(SensorNode(nodeNumber=pulley_nodes[1], storeInternal=True,
                                       outputVariableType=exu.OutputVariableType.AngularVelocity))
    s_drive = mbs.AddSensor(SensorObject(objectNumber=driver, storeInternal=True,
                                         outputVariableType=exu.OutputVariableType.Force))
    h = dict(SC=SC, elements=elements, contacts=contacts, fixes=fixes, driver=driver, s_speed=s_speed,
             s_drive=s_drive, lengths=[mbs.GetObjectParameter(e, "length") for e in elements],
             l_seg=l_seg, length=length, pts=pts)
    return mbs, h


def span_tensions(mbs, h) -> tuple[float, float]:
    """Axial force where the top (y > 0) and bottom span cross x = C/2 [N]."""
    import exudyn as exu
    cur = exu.ConfigurationType.Current
    P = np.array([mbs.GetObjectOutputBody(e, exu.OutputVariableType.Position, localPosition=[0.5 * L, 0, 0],
                                          configuration=cur)[:2] for e, L in zip(h["elements"], h["lengths"])])
    out = []
    for sign in (1.0, -1.0):
        cand = np.where(P[:, 1] * sign > 0)[0]
        i = int(cand[np.argmin(np.abs(P[cand, 0] - C / 2))])
        e, L = h["elements"][i], h["lengths"][i]
        xs = np.linspace(0.0, 1.0, 21)
        px = [mbs.GetObjectOutputBody(e, exu.OutputVariableType.Position, localPosition=[x * L, 0, 0],
                                      configuration=cur)[0] for x in xs]
        x = float(np.interp(C / 2, px, xs)) if px[-1] > px[0] else float(np.interp(C / 2, px[::-1], xs[::-1]))
        out.append(float(mbs.GetObjectOutputBody(e, exu.OutputVariableType.ForceLocal, localPosition=[x * L, 0, 0],
                                                 configuration=cur)))
    return out[0], out[1]


def static_settings():
    import exudyn as exu
    ss = exu.SimulationSettings()
    ss.linearSolverType = exu.LinearSolverType.EigenSparse
    ss.staticSolver.adaptiveStep = False
    ss.staticSolver.numberOfLoadSteps = 10
    ss.staticSolver.loadStepGeometric = True
    ss.staticSolver.loadStepGeometricRange = 1e3
    ss.staticSolver.stabilizerODE2term = 1e6
    ss.staticSolver.newton.relativeTolerance = 1e-8
    ss.staticSolver.newton.absoluteTolerance = 1e-6
    ss.staticSolver.newton.maxIterations = 50
    ss.staticSolver.newton.numericalDifferentiation.minimumCoordinateSize = 1
    ss.staticSolver.newton.numericalDifferentiation.relativeEpsilon = 1e-5
    ss.staticSolver.verboseMode = 0
    ss.solutionSettings.writeSolutionToFile = False
    return ss


def solve_static(mbs, h, p: ExudynParams):
    """Frictionless static solution at rest, pulleys and one belt node held; then release them."""
    mbs.SetObjectParameter(h["driver"], "activeConnector", False)
    for co in h["contacts"]:
        mbs.SetObjectParameter(co, "frictionCoefficient", 0.0)
        mbs.SetObjectParameter(co, "contactDamping", 0.0)
        mbs.SetObjectParameter(co, "frictionVelocityPenalty", 0.0)
    mbs.SolveStatic(static_settings(), updateInitialValues=True)
    tensions = span_tensions(mbs, h)
    for co in h["contacts"]:
        mbs.SetObjectParameter(co, "frictionCoefficient", MU)
        mbs.SetObjectParameter(co, "contactDamping", p.contact_damping_per_length * h["l_seg"])
        mbs.SetObjectParameter(co, "frictionVelocityPenalty", p.friction_damping_per_length * h["l_seg"])
    mbs.SetObjectParameter(h["driver"], "activeConnector", True)
    for f in h["fixes"]:
        mbs.SetObjectParameter(f, "activeConnector", False)
    return tensions


def seat_radii(mbs, h) -> list[float]:
    """Mean distance of the belt's axis from each pulley centre over the middle of its wrap [m]."""
    import exudyn as exu
    out = []
    for c, r in (((0.0, 0.0), R1), ((C, 0.0), R2)):
        d = []
        for e, L in zip(h["elements"], h["lengths"]):
            for x in np.linspace(0.0, 1.0, 9)[:-1]:
                q = mbs.GetObjectOutputBody(e, exu.OutputVariableType.Position, localPosition=[x * L, 0, 0],
                                            configuration=exu.ConfigurationType.Current)
                # the wrap's middle: 60 deg either side of the outer apex
                if abs(q[1] - c[1]) < r * math.sin(math.radians(60)) and (q[0] - c[0]) * (c[0] - C / 2) > 0:
                    d.append(math.hypot(q[0] - c[0], q[1] - c[1]))
        out.append(float(np.mean(d)))
    return out


def exudyn_rest_tension(T_pre: float, p: ExudynParams, radii: list | None = None) -> float:
    mbs, h = build_exudyn(T_pre, 0.0, 0.0, p)
    mbs.Assemble()
    top, bottom = solve_static(mbs, h, p)
    if radii is not None:
        radii.extend(seat_radii(mbs, h))
    return 0.5 * (top + bottom)


def match_rest_tension(target: float, p: ExudynParams) -> tuple[float, float, list]:
    """Pre-strain tension whose static mean span tension is target (secant iteration)."""
    x0, x1 = target, target * 1.01
    f0, f1 = exudyn_rest_tension(x0, p) - target, exudyn_rest_tension(x1, p) - target
    hist = [(x0, f0 + target), (x1, f1 + target)]
    for _ in range(6):
        if abs(f1) < 1e-3 * target * 1e-2:
            break
        x0, x1, f0 = x1, x1 - f1 * (x1 - x0) / (f1 - f0), f1
        f1 = exudyn_rest_tension(x1, p) - target
        hist.append((x1, f1 + target))
    return x1, f1 + target, hist


def run_exudyn_case(T_pre: float, omega: float, torque: float, p: ExudynParams) -> dict:
    import exudyn as exu
    mbs, h = build_exudyn(T_pre, omega, torque, p)
    samples = []

    def pre_step(mbs_, t):
        if not samples or t - samples[-1][0] >= p.sample - 1e-9:
            samples.append((t, *span_tensions(mbs_, h)))
        return True

    mbs.Assemble()
    rest = solve_static(mbs, h, p)
    mbs.SetPreStepUserFunction(pre_step)
    V = omega * R1
    period = h["length"] / V
    t_end = p.settle + p.ramp + p.revolutions * period
    ss = exu.SimulationSettings()
    ss.linearSolverType = exu.LinearSolverType.EigenSparse
    ss.timeIntegration.endTime = t_end
    ss.timeIntegration.numberOfSteps = int(round(t_end / p.step))
    ss.timeIntegration.verboseMode = 1
    ss.timeIntegration.newton.useModifiedNewton = True
    ss.timeIntegration.newton.numericalDifferentiation.minimumCoordinateSize = 1
    ss.timeIntegration.discontinuous.maxIterations = 7
    ss.timeIntegration.generalizedAlpha.spectralRadius = p.spectral_radius
    ss.solutionSettings.writeSolutionToFile = False
    ss.solutionSettings.sensorsWritePeriod = p.sample
    t0 = time.perf_counter()
    mbs.SolveDynamic(ss)
    wall = time.perf_counter() - t0
    S = np.array(samples)
    om = mbs.GetSensorStoredData(h["s_speed"])
    fd = mbs.GetSensorStoredData(h["s_drive"])

    def mean_over(data, col, t_a, t_b):
        k = (data[:, 0] > t_a) & (data[:, 0] <= t_b)
        return float(np.mean(data[k, col]))

    t_b, t_a, t_m = t_end, t_end - period, t_end - 0.5 * period
    speed = mean_over(om, 3, t_a, t_b)
    drive_torque = abs(mean_over(fd, 1, t_a, t_b))    # constraint torque on the driving pulley [N m]
    p_in = drive_torque * omega
    p_out = torque * speed
    top, bottom = mean_over(S, 1, t_a, t_b), mean_over(S, 2, t_a, t_b)
    # steadiness: the two halves of the averaged revolution
    halves = [(mean_over(S, 1, t_a, t_m), mean_over(S, 2, t_a, t_m)), (mean_over(S, 1, t_m, t_b),
                                                                      mean_over(S, 2, t_m, t_b))]
    return {
        "rest_span_tension_N": list(rest), "tight_N": top, "slack_N": bottom,
        "tight_std_N": float(np.std(S[(S[:, 0] > t_a), 1])), "slack_std_N": float(np.std(S[(S[:, 0] > t_a), 2])),
        "halves_N": halves, "driven_speed_rad_s": speed, "slip": 1.0 - speed * R2 / (omega * R1),
        "driving_torque_Nm": drive_torque, "input_power_W": p_in, "output_power_W": p_out,
        "loss_W": p_in - p_out, "wall_s": wall, "t_end_s": t_end, "steps": ss.timeIntegration.numberOfSteps,
    }


def run_exudyn(out: Path, ours: dict, p: ExudynParams, cases: list[str]) -> dict:
    import exudyn as exu
    target = float(np.mean(ours["cases"]["rest"]["steady"]["span_tension_N"]))
    t0 = time.perf_counter()
    T_pre, rest, hist = match_rest_tension(target, p)
    print(f"exudyn: pre-strain tension {T_pre:.3f} N gives rest span tension {rest:.3f} N "
          f"(target {target:.3f} N) in {time.perf_counter() - t0:.1f} s", flush=True)
    radii: list = []
    exudyn_rest_tension(T_pre, p, radii)
    res = {"exudyn_version": exu.__version__, "target_rest_N": target, "pre_strain_tension_N": T_pre,
           "rest_seat_radius_m": radii,
           "rest_N": rest, "secant": hist, "params": {k: getattr(p, k) for k in dir(p) if not k.startswith("_")},
           "T_installed_300_rest_N": exudyn_rest_tension(300.0, p), "cases": {}}
    name = "exudyn.json" if cases == RUNNING else "exudyn_" + "_".join(cases) + ".json"
    base = ExudynParams()
    variant = [f"{k}{getattr(p, k):g}" for k in ("n_elements", "step", "spectral_radius")
               if getattr(p, k) != getattr(base, k)]
    if variant:  # a resolution check: kept out of the comparison table
        name = name.replace("exudyn", "exudyn_var-" + "-".join(variant), 1)
    for cid in cases:
        omega, torque = ours["cases"][cid]["driving_speed_rad_s"], ours["cases"][cid]["load_torque_Nm"]
        r = run_exudyn_case(T_pre, omega, torque, p)
        res["cases"][cid] = r
        print(f"exudyn {cid}: tight {r['tight_N']:.2f} N, slack {r['slack_N']:.2f} N, slip {r['slip']:.3e}, "
              f"{r['wall_s']:.0f} s", flush=True)
        write_json(out / name, res)
    return res


def load_exudyn(out: Path) -> dict:
    """exudyn.json, completed by the cases of exudyn_<ids>.json (runs of some cases only)."""
    files = sorted(f for f in out.glob("exudyn*.json") if "_var-" not in f.name)
    if not files:
        raise SystemExit(f"no Exudyn results in {out}")
    res = json.loads(files[0].read_text())
    for f in files[1:]:
        res["cases"].update(json.loads(f.read_text())["cases"])
    return res


# --------------------------------------------------------------------------
# comparison table
# --------------------------------------------------------------------------
def table(ours: dict, exu: dict) -> str:
    rows = ["| load | quantity | Exudyn | ours steady | diff | ours transient | diff | ours steady, c_p matched | diff "
            "| ours transient, c_p matched | diff |", "|---|---|---|---|---|---|---|---|---|---|---|"]

    def rel(a, b):
        return f"{(a - b) / abs(b) * 100:+.2f} %" if b else "—"

    for cid in RUNNING:
        torque = f'{ours["cases"][cid]["load_torque_Nm"]:g}'
        e = exu["cases"].get(cid)
        if e is None:
            continue
        runs = [ours["cases"][cid]["steady"], ours["cases"][cid]["transient"],
                ours["cases"][cid + "_cd"]["steady"], ours["cases"][cid + "_cd"]["transient"]]
        # span 0 driving->driven is the slack span, span 1 driven->driving the tight one
        q = [
            ("tight-span tension [N]", e["tight_N"], [r["span_tension_N"][1] for r in runs], "{:.1f}"),
            ("slack-span tension [N]", e["slack_N"], [r["span_tension_N"][0] for r in runs], "{:.1f}"),
            ("tight − slack [N]", e["tight_N"] - e["slack_N"],
             [r["span_tension_N"][1] - r["span_tension_N"][0] for r in runs], "{:.1f}"),
            ("driven speed [rad/s]", e["driven_speed_rad_s"], [r["pulleys"]["driven"]["speed_rad_s"] for r in runs],
             "{:.4f}"),
            ("slip [1e-4]", 1e4 * e["slip"], [1e4 * r["pulleys"]["driven"]["slip"] for r in runs], "{:.2f}"),
            ("input − output power [W]", e["loss_W"], [r["input_power_W"] - r["output_power_W"] for r in runs],
             "{:.2f}"),
        ]
        for name, a, bs, f in q:
            cells = " | ".join(f"{f.format(b)} | {'' if 'slip' in name else rel(b, a)}" for b in bs)
            rows.append(f"| {torque} N m | {name} | {f.format(a)} | {cells} |")
    return "\n".join(rows)


def write_json(path: Path, data: dict) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_suffix(".tmp")
    tmp.write_text(json.dumps(data, indent=1))
    os.replace(tmp, path)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", type=Path, default=Path("exudyn_comparison"))
    ap.add_argument("--part", choices=["all", "ours", "exudyn", "table"], default="all")
    ap.add_argument("--cases", default=",".join(RUNNING), help="Exudyn: running cases to compute (ids)")
    ap.add_argument("--elements", type=int, default=ExudynParams.n_elements, help="Exudyn: ANCF elements")
    ap.add_argument("--step", type=float, default=ExudynParams.step, help="Exudyn: time step [s]")
    ap.add_argument("--spectral-radius", type=float, default=ExudynParams.spectral_radius,
                    help="Exudyn: generalized-alpha rho_inf")
    a = ap.parse_args()
    p = ExudynParams()
    p.n_elements, p.step, p.spectral_radius = a.elements, a.step, a.spectral_radius
    ours = run_ours(a.out) if a.part in ("all", "ours") else json.loads((a.out / "ours.json").read_text())
    if a.part in ("all", "exudyn"):
        run_exudyn(a.out, ours, p, a.cases.split(","))
        exu = load_exudyn(a.out)
    elif a.part == "table":
        exu = load_exudyn(a.out)
    else:
        return 0
    print(table(ours, exu))
    return 0


if __name__ == "__main__":
    sys.exit(main())
