"""What the fluid's step costs in developed flow, from solver logs:
`.venv/bin/python tools/fluid_cost.py RUN_OR_LOG ... [--last S]`.  For each
run (its log.denseParticleFoamLoth) over the last S simulated seconds
(default 0.5): the pressure iterations a step, the initial residual of a
step's first and last pressure solve, the median fluid split (momentum,
pressure, k-epsilon) and the median CPU seconds of a step (pycase.logs.
fluid_cost).  Runs that shared the cores compare only with each other."""
import argparse
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from pycase import foamenv  # noqa: E402
from pycase.logs import FLUID_PARTS, fluid_cost  # noqa: E402


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("runs", nargs="+", type=Path, help="run directories or solver logs")
    parser.add_argument("--last", type=float, default=0.5, metavar="S", help="simulated seconds at the end (0.5)")
    args = parser.parse_args(argv)
    print("run | steps | p iterations a step | first p initial residual | last p initial residual | "
          + " | ".join(f"{part} (s)" for part in FLUID_PARTS) + " | step CPU (s)")
    for path in args.runs:
        log = path / f"log.{foamenv.SOLVER}" if path.is_dir() else path
        c = fluid_cost(log, args.last)
        print(" | ".join([str(path), str(c["steps"]), f"{c['p_iterations_per_step']:.1f}",
                          f"{c['p_first_initial_residual']:.3g}", f"{c['p_last_initial_residual']:.3g}",
                          *("–" if c[f"{part}_s"] is None else f"{c[f'{part}_s']:.3f}" for part in FLUID_PARTS),
                          "–" if c["step_cpu_s"] is None else f"{c['step_cpu_s']:.3f}"]))
    return 0


if __name__ == "__main__":
    sys.exit(main())
