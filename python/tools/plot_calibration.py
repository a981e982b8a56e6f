#!/usr/bin/env python3
"""Plot a calibration: reference vs fit vs leave-one-out per case.

    plot_calibration.py DIR      reads DIR/calibration_report.csv, writes DIR/calibration.png

The figure is vbeltcore.plots.plot_calibration, loaded from this checkout's
python/vbeltcore/plots.py by path (the compiled module is not needed; numpy
and matplotlib are). `belt_sim calibrate` runs this script; without
matplotlib it exits with status 1 and a message, and belt_sim notes that the
plot was skipped (calibration.yaml and calibration_report.csv are complete).
"""
import importlib.util
import os
import sys


def main(argv):
    if len(argv) != 2:
        print("usage: plot_calibration.py DIR", file=sys.stderr)
        return 2
    here = os.path.dirname(os.path.abspath(__file__))
    spec = importlib.util.spec_from_file_location("vbelt_plots", os.path.join(here, "..", "vbeltcore", "plots.py"))
    plots = importlib.util.module_from_spec(spec)
    try:
        spec.loader.exec_module(plots)
        out = plots.plot_calibration(argv[1])
    except ImportError as e:
        print(f"plot_calibration: {e}; no calibration.png", file=sys.stderr)
        return 1
    print(f"plot_calibration: wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
