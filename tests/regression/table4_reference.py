#!/usr/bin/env python3
"""Regression reference of the main job (data/table4.yaml, its own settings).

    table4_reference.py --belt-sim BELT_SIM --out DIR      run and compare
    table4_reference.py --belt-sim BELT_SIM --update       rewrite the reference
    table4_reference.py --compare REFERENCE.csv RESULT.csv compare two files
    table4_reference.py --self-test                        the comparison catches planted errors

The run is `BELT_SIM --case data/table4.yaml --jobs 2 -q --out DIR`; its
summary.csv and case_7/temperature.csv are compared with the stored copies in
tests/regression/reference/ (README.md there says when they may change).

Comparison: same header, same number of rows; a cell that parses as a number
on both sides is numeric, any other cell is compared as a string. Numbers
agree when |a - b| <= max(REL_TOL * max(|a|, |b|), floor), the floor taken
from the column's unit suffix (ABS_FLOOR). belt_sim prints 10 significant
digits (%.10g), so one unit in the last digit is 1e-10 to 1e-9 relative:
REL_TOL = 2e-9 admits a last-digit flip from round-off (another compiler,
another summation order) and nothing larger. The absolute floors only matter
for values that are zero up to round-off (an unloaded pulley's torque, a
difference of equal temperatures); each is far below anything physical in
its unit. Only the Python standard library is used.
"""
from __future__ import annotations

import csv
import math
import os
import shutil
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE_DIR = os.path.dirname(os.path.dirname(HERE))
REFERENCE_DIR = os.path.join(HERE, "reference")
CASE_TABLE = os.path.join(SOURCE_DIR, "data", "table4.yaml")
# (file in the results folder, stored reference file)
FILES = [("summary.csv", "table4_summary.csv"),
         (os.path.join("case_7", "temperature.csv"), "table4_case7_temperature.csv")]

REL_TOL = 2e-9
# Absolute floor by column-name suffix (SI units as the names say); the
# longest matching suffix wins, DEFAULT_FLOOR for dimensionless columns.
ABS_FLOOR = {
    "_C": 1e-9,        # temperature, K
    "_K": 1e-9,        # temperature (or difference), K
    "_W": 1e-12,       # power, W
    "_W_m2": 1e-9,     # heat flux, W/m^2
    "_W_m3": 1e-6,     # volumetric heat source, W/m^3
    "_W_m2K": 1e-12,   # heat transfer coefficient, W/(m^2 K)
    "_Nm": 1e-12,      # torque, N m
    "_N": 1e-9,        # force, N
    "_deg": 1e-12,     # angle, degree
    "_s": 1e-9,        # time, s
    "_m_s": 1e-12,     # speed, m/s
    "_rpm": 1e-9,      # rotational speed, rpm
}
DEFAULT_FLOOR = 1e-15
MAX_REPORTED = 50


def abs_floor(column):
    best = ""
    for suffix in ABS_FLOOR:
        if column.endswith(suffix) and len(suffix) > len(best):
            best = suffix
    return ABS_FLOOR[best] if best else DEFAULT_FLOOR


def number(text):
    try:
        return float(text)
    except ValueError:
        return None


def read_csv(path):
    with open(path, newline="", encoding="utf-8") as f:
        return list(csv.reader(f))


def compare(reference_path, result_path):
    """Return a list of mismatch descriptions (empty when the files agree)."""
    ref, got = read_csv(reference_path), read_csv(result_path)
    name = os.path.basename(result_path)
    if not ref or not got:
        return [f"{name}: empty file (reference {len(ref)} lines, result {len(got)} lines)"]
    if ref[0] != got[0]:
        return [f"{name}: header differs\n  reference: {','.join(ref[0])}\n  result:    {','.join(got[0])}"]
    header = ref[0]
    problems = []
    if len(ref) != len(got):
        problems.append(f"{name}: {len(got) - 1} data rows, reference has {len(ref) - 1}")
    for i, (r, g) in enumerate(zip(ref[1:], got[1:]), start=1):
        # Rows are named by their first column (case id, time).
        where = f"{name} row {i} ({header[0]}={r[0] if r else ''})"
        if len(r) != len(header) or len(g) != len(header):
            problems.append(f"{where}: {len(g)} cells, reference {len(r)}, header {len(header)}")
            continue
        for column, a, b in zip(header, r, g):
            x, y = number(a), number(b)
            if x is None or y is None:
                if a != b:
                    problems.append(f"{where} column {column}: result '{b}', reference '{a}'")
                continue
            if math.isnan(x) or math.isnan(y):
                if not (math.isnan(x) and math.isnan(y)):
                    problems.append(f"{where} column {column}: result {b}, reference {a}")
                continue
            if math.isinf(x) or math.isinf(y):
                if x != y:
                    problems.append(f"{where} column {column}: result {b}, reference {a}")
                continue
            diff = abs(x - y)
            scale = max(abs(x), abs(y))
            tol = max(REL_TOL * scale, abs_floor(column))
            if diff > tol:
                rel = diff / scale if scale > 0 else math.inf
                problems.append(f"{where} column {column}: result {b}, reference {a}, "
                                f"relative difference {rel:.3g} (absolute {diff:.3g}, tolerance {tol:.3g})")
    return problems


def report(problems):
    for p in problems[:MAX_REPORTED]:
        print(p)
    if len(problems) > MAX_REPORTED:
        print(f"... and {len(problems) - MAX_REPORTED} more")


def run_belt_sim(belt_sim, out):
    if os.path.isdir(out):
        shutil.rmtree(out)
    cmd = [belt_sim, "--case", CASE_TABLE, "--jobs", "2", "-q", "--out", out]
    print("running: " + " ".join(cmd), flush=True)
    rc = subprocess.run(cmd).returncode
    if rc != 0:
        print(f"belt_sim exited with status {rc}")
    return rc


def check(belt_sim, out):
    if run_belt_sim(belt_sim, out) != 0:
        return 1
    problems = []
    for result, reference in FILES:
        problems += compare(os.path.join(REFERENCE_DIR, reference), os.path.join(out, result))
    if problems:
        report(problems)
        print(f"{len(problems)} difference(s) from the stored reference (tests/regression/reference/). "
              "If the model was changed deliberately, regenerate it as its README.md says.")
        return 1
    print(f"regression reference: {len(FILES)} files agree (relative tolerance {REL_TOL:g})")
    return 0


def update(belt_sim):
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "table4")
        if run_belt_sim(belt_sim, out) != 0:
            return 1
        for result, reference in FILES:
            shutil.copyfile(os.path.join(out, result), os.path.join(REFERENCE_DIR, reference))
            print(f"wrote {os.path.join(REFERENCE_DIR, reference)}")
    return 0


def self_test():
    """Planted differences must each be reported once; an identical copy must pass."""
    with tempfile.TemporaryDirectory() as tmp:
        ref = os.path.join(REFERENCE_DIR, FILES[0][1])
        rows = read_csv(ref)
        header = rows[0]

        def write(name, table):
            path = os.path.join(tmp, name)
            with open(path, "w", newline="", encoding="utf-8") as f:
                csv.writer(f, lineterminator="\n").writerows(table)
            return path

        clean = compare(ref, write("same.csv", rows))
        if clean:
            print("self-test: an identical copy was reported:\n  " + "\n  ".join(clean))
            return 1
        failures = []

        def expect(label, table, needle):
            got = compare(ref, write(label + ".csv", table))
            if len(got) != 1 or needle not in got[0]:
                failures.append(f"{label}: expected one problem containing '{needle}', got {got}")

        col = header.index("T_steady_C")
        row = 7
        x = float(rows[row][col])
        # Round-off (a flip of the 10th significant digit) passes.
        t = [r[:] for r in rows]
        t[row][col] = "%.10g" % (x * (1 + 1.5e-9))
        got = compare(ref, write("roundoff.csv", t))
        if got:
            failures.append(f"roundoff: a last-digit change was reported: {got}")
        # A change of 1e-8 relative is reported with both values and the difference.
        t = [r[:] for r in rows]
        t[row][col] = "%.10g" % (x * (1 + 1e-8))
        y = float(t[row][col])
        expect("perturbed", t, f"row {row} ({header[0]}={rows[row][0]}) column T_steady_C: result {t[row][col]}, "
                               f"reference {rows[row][col]}, relative difference {abs(y - x) / max(abs(x), abs(y)):.3g}")
        # Near zero the floor decides: 1e-10 N m on a zero torque is reported.
        tcol = next(i for i, h in enumerate(header) if h.endswith("_Nm") and float(rows[1][i]) == 0.0)
        t = [r[:] for r in rows]
        t[1][tcol] = "1e-10"
        expect("zero", t, f"column {header[tcol]}: result 1e-10, reference 0")
        t = [r[:] for r in rows]
        t[2][header.index("status")] = "failed"
        expect("string", t, "column status: result 'failed', reference 'ok'")
        t = [r[:] for r in rows]
        t[0] = t[0][:-1] + ["other"]
        expect("header", t, "header differs")
        expect("rows", rows[:-1], "data rows, reference has")
        t = [r[:] for r in rows]
        t[3][col] = "nan"
        expect("nan", t, "column T_steady_C: result nan")
        if failures:
            print("self-test:\n  " + "\n  ".join(failures))
            return 1
    print("self-test: planted differences reported, round-off and an identical copy pass")
    return 0


def main(argv):
    args = argv[1:]
    if args == ["--self-test"]:
        return self_test()
    if len(args) == 3 and args[0] == "--compare":
        problems = compare(args[1], args[2])
        report(problems)
        return 1 if problems else 0
    if len(args) == 4 and args[0] == "--belt-sim" and args[2] == "--out":
        return check(args[1], os.path.abspath(args[3]))
    if len(args) == 3 and args[0] == "--belt-sim" and args[2] == "--update":
        return update(args[1])
    print(__doc__)
    return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv))
