"""The command line the examples share: --table (default data/table4.yaml),
--quick and --out; each example adds its own options to the parser."""
from __future__ import annotations

import argparse
import pathlib

ROOT = pathlib.Path(__file__).resolve().parents[2]


def example_parser(doc: str, out: str, quick_help: str | None = None) -> argparse.ArgumentParser:
    """An argument parser with the example's docstring as its help and the shared options."""
    ap = argparse.ArgumentParser(description=doc, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--table", default=str(ROOT / "data" / "table4.yaml"), help="case table YAML")
    ap.add_argument("--quick", action="store_true", help=quick_help)
    ap.add_argument("--out", default=out, help="output folder (created)")
    return ap


def parse_with_out(ap: argparse.ArgumentParser, argv=None) -> tuple[argparse.Namespace, pathlib.Path]:
    """Parse `argv`; create the --out folder and return it with the arguments."""
    args = ap.parse_args(argv)
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    return args, out
