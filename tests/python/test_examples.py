"""The examples in python/examples run (reduced settings) and write their figures."""
from __future__ import annotations

import os
import subprocess
import sys

import pytest

from conftest import SOURCE_DIR

EXAMPLES = SOURCE_DIR / "python" / "examples"


def run_example(name, *args):
    env = dict(os.environ, MPLBACKEND="Agg")
    return subprocess.run([sys.executable, str(EXAMPLES / name), *args], capture_output=True, text=True,
                          timeout=600, env=env)


def test_paper_study(tmp_path):
    proc = run_example("paper_study.py", "--quick", "--losses", "given", "--out", str(tmp_path))
    assert proc.returncode == 0, proc.stderr
    for name in ("layout.png", "rise_speed.png", "rise_torque.png", "losses_speed.png", "losses_torque.png",
                 "field_hottest.png", "summary.csv"):
        assert (tmp_path / name).stat().st_size > 0, name
    # Without published losses the extreme case is reported, not hidden.
    assert "extreme  failed" in proc.stdout


@pytest.mark.parametrize("case", ["10"])
def test_parameter_study(tmp_path, case):
    proc = run_example("parameter_study.py", "--quick", "--case", case, "--out", str(tmp_path))
    assert proc.returncode == 0, proc.stderr
    lines = (tmp_path / "parameter_study.csv").read_text().splitlines()
    assert len(lines) == 1 + 2 * 4
    rows = [line.split(",") for line in lines[1:]]
    ambient = [(float(r[1]), float(r[5])) for r in rows if r[0] == "ambient_C"]
    # Steady temperature rises with the ambient temperature, less than one for one: the warmer
    # rubber's loss factor is lower (the loss model's WLF shift), so the rise over ambient falls.
    rises = [T - Ta for Ta, T in ambient]
    assert all(b[1] > a[1] for a, b in zip(ambient, ambient[1:]))
    assert all(b < a for a, b in zip(rises, rises[1:]))
    assert max(rises) - min(rises) < 0.5 * max(rises)


def test_operating_map(tmp_path):
    proc = run_example("operating_map.py", "--quick", "--out", str(tmp_path))
    assert proc.returncode == 0, proc.stderr
    lines = (tmp_path / "operating_map.csv").read_text().splitlines()
    assert len(lines) == 1 + 4
    rows = [dict(zip(lines[0].split(","), line.split(","))) for line in lines[1:]]
    assert all(r["status"] == "ok" for r in rows)
    T = {(float(r["speed_rpm"]), float(r["torque_driven2_Nm"])): float(r["T_steady_C"]) for r in rows}
    # Faster and more loaded: hotter.
    assert T[(800.0, 0.0)] > T[(400.0, 0.0)] and T[(400.0, 60.0)] > T[(400.0, 0.0)]
    assert (tmp_path / "operating_map.png").stat().st_size > 0
