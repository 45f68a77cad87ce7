"""I_total against the inlet solids fraction: a sweep through pycase's Python API.

    .venv/bin/python examples/sweep_cv.py                      # smoke pipe, C_v 0, 0.5, 1 %
    .venv/bin/python examples/sweep_cv.py --preset quick --cv 1,2.5,5 --out runs/sweep-quick

Each C_v is one run directory under --out; running the script again resumes
or skips what is there (Run.run resumes the same case).  The test suite runs
it on short runs (tests/cases/test_examples.py).
"""
from __future__ import annotations

import argparse
from pathlib import Path

from pycase import Run, make_config


def sweep(preset: str, cvs_percent: list[float], out: Path, end_time: float | None = None,
          window: float | None = None) -> list[dict]:
    """One run per C_v (in %); their pressure results."""
    rows = []
    for cv in cvs_percent:
        cfg = make_config(preset, cv=cv / 100, end_time=end_time, window=window)  # SI: a fraction
        summary = Run(out / f"cv{cv:g}", cfg).run(quiet=True)
        p = summary["pressure"]
        rows.append({"cv_percent": cv, "I_total": p["I_total"], "I_total_stderr": p["I_total_stderr"],
                     "in_pipe": summary["particles"]["in_pipe"]})
        print(f"C_v {cv:g} %: I_total {p['I_total']:.4f} +- {p['I_total_stderr']:.4f}, "
              f"{summary['particles']['in_pipe']} particles in the pipe")
    return rows


def main(argv: list[str] | None = None) -> list[dict]:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--preset", default="smoke")
    parser.add_argument("--cv", default="0,0.5,1", help="C_v values in %% (default 0,0.5,1)")
    parser.add_argument("--end-time", type=float, help="simulated time in s (default: the preset's)")
    parser.add_argument("--window", type=float, help="averaging window in s (default: the preset's)")
    parser.add_argument("--out", type=Path, default=Path("runs/sweep-cv"))
    args = parser.parse_args(argv)
    return sweep(args.preset, [float(v) for v in args.cv.split(",")], args.out, args.end_time, args.window)


if __name__ == "__main__":
    main()
