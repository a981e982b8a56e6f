#!/usr/bin/env python3
"""Operating map: steady belt temperature and life over driving speed × load
torque, with the losses of the belt-chain model solved for its steady
running state (dynamics method "steady", about a second per point).

Steps
  1. Take the drive and tension of data/table4.yaml (4LZ-6A, 120 N slack span).
  2. Build one case per (speed, torque on driven2) grid point.
  3. Run the points on a concurrent.futures executor (threads by default;
     vbeltcore releases the GIL while it solves, so threads run in parallel;
     any executor with submit(), e.g. a dask.distributed Client, works the
     same way through map_points()).
  4. Write operating_map.csv and draw T_steady and the life factor as maps.

Usage
  python3 python/examples/operating_map.py [--quick] [--workers 2] [--out results/operating_map]
`--quick` uses a 2 × 2 grid and reduced thermal settings.
"""
from __future__ import annotations

import concurrent.futures as cf
import csv
import math
import sys

import numpy as np

import vbeltcore as vb
from vbeltcore.plots import _pyplot
from example_cli import example_parser, parse_with_out


def map_points(executor, cases, options):
    """Run every case on the executor; results in the order of `cases`."""
    futures = [executor.submit(vb.run_case, c, options) for c in cases]
    return [f.result() for f in futures]


def main(argv=None) -> int:
    ap = example_parser(__doc__, "results/operating_map", "2 x 2 grid, reduced thermal settings")
    ap.add_argument("--workers", type=int, default=2)
    args, out = parse_with_out(ap, argv)

    table = vb.load_case_table(args.table)
    base = table.case("7")
    opts = vb.read_settings(args.table)           # the table's settings: dynamics, method steady
    opts.loss_source = vb.LossSource.DYNAMICS
    opts.dynamics.method = vb.DynamicsMethod.STEADY
    opts.duration, opts.time_step, opts.settle = 60.0, 2.0, True
    if args.quick:
        opts.element_size = 1e-3
    speeds = np.array([400.0, 800.0]) if args.quick else np.linspace(300.0, 1100.0, 5)   # rpm
    torques = np.array([0.0, 60.0]) if args.quick else np.linspace(0.0, 90.0, 4)         # N m on driven2

    cases = []
    for i, n in enumerate(speeds):
        for k, M in enumerate(torques):
            c = base.copy()
            c.id = f"n{i}_M{k}"
            c.driving_speed = float(n) * 2.0 * math.pi / 60.0
            c.load_torque = {"driven1": 0.0, "driven2": float(M)}
            cases.append(c)
    with cf.ThreadPoolExecutor(max_workers=args.workers) as ex:
        results = map_points(ex, cases, opts)

    with open(out / "operating_map.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["speed_rpm", "torque_driven2_Nm", "status", "P_ext_total_W", "P_int_W", "T_steady_C",
                    "life_factor"])
        for c, r in zip(cases, results):
            w.writerow([c.driving_speed * 60.0 / (2.0 * math.pi), c.load_torque["driven2"],
                        "ok" if r.ok else r.error, r.losses.external_total(), r.losses.internal, (r.thermal.T_steady_sensor - 273.15),
                        r.life.life_factor])
    T = np.array([(r.thermal.T_steady_sensor - 273.15) if r.ok else np.nan for r in results]).reshape(len(speeds), len(torques))
    life = np.array([r.life.life_factor if r.ok else np.nan for r in results]).reshape(len(speeds), len(torques))

    plt = _pyplot()
    fig, axes = plt.subplots(1, 2, figsize=(10, 4))
    for ax, field, label in ((axes[0], T, "steady belt temperature [°C]"), (axes[1], life, "life factor L/L_ref [-]")):
        mesh = ax.pcolormesh(torques, speeds, field, shading="nearest")
        fig.colorbar(mesh, ax=ax, label=label)
        ax.set_xlabel("load torque on driven2 [N m]")
        ax.set_ylabel("driving speed [rpm]")
    fig.suptitle("4LZ-6A operating map (belt-chain losses, steady solver)")
    fig.tight_layout()
    fig.savefig(out / "operating_map.png", dpi=120)
    failed = sum(not r.ok for r in results)
    for c, r in zip(cases, results):
        n = c.driving_speed * 60.0 / (2.0 * math.pi)
        print(f"  {n:6.0f} rpm {c.load_torque['driven2']:5.1f} N m  " +
              (f"T_steady = {(r.thermal.T_steady_sensor - 273.15):6.2f} C, life factor {r.life.life_factor:.3f}" if r.ok else f"failed: {r.error}"))
    print(f"results in {out}/ ({failed} failed)")
    return 0 if failed == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
