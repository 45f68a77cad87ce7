"""`make reference`: run the CI's smoke cases and store their profiles and
pressure figures as the reference CI compares with (tests/reference/).
Deliberate: review the diff of tests/reference/ before committing it."""
import json
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))  # the tests' reference runs
from reference_runs import REFERENCE, RUNS, make_run, reference_record  # noqa: E402


def main() -> int:
    commit = subprocess.run(["git", "rev-parse", "HEAD"], capture_output=True, text=True).stdout.strip()
    # changes to anything but the reference files themselves (a second
    # `make reference` over the first's output is still clean)
    dirty = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no", "--", ".",
                            ":!tests/reference"], capture_output=True, text=True).stdout.strip()
    REFERENCE.mkdir(exist_ok=True)
    with tempfile.TemporaryDirectory() as tmp:
        for name in RUNS:
            out, summary, _ = make_run(Path(tmp) / name, name)
            shutil.copy(out / "results" / "profiles.csv", REFERENCE / f"{name}_profiles.csv")
            (REFERENCE / f"{name}.json").write_text(json.dumps(reference_record(summary), indent=2) + "\n")
            print(f"make reference: {name}: I_total {summary['pressure']['I_total']:.4f} +- "
                  f"{summary['pressure']['I_total_stderr']:.4f}")
    lines = ["# Reference data of the CI's smoke runs", "",
             f"Produced by `make reference` (`tools/make_reference.py`) at commit `{commit}`"
             + (" with uncommitted changes" if dirty else "") + ".", "",
             "| files | run | command |", "|---|---|---|"]
    for name, argv in RUNS.items():
        lines.append(f"| `{name}.json`, `{name}_profiles.csv` | {name} | "
                     f"`{' '.join(['run-case run --preset smoke', *argv])}` |")
    lines += ["", "`<name>_profiles.csv` is the run's `results/profiles.csv`; `<name>.json` holds its",
              "`summary.json` pressure and particle figures. `tests/cases/test_smoke_run.py` runs the same",
              "cases (`tests/reference_runs.py`) and fails when a profile value or I_total moves by more",
              "than 4 combined standard errors (batch means of the run and of the reference) plus a",
              "floor per quantity (`FLOORS`). On the machine kind that made them (`machine` in",
              "`<name>.json`: the CPU model and its maths-relevant flags) it also compares them bit for",
              "bit (`exact_differences`): the serial runs are deterministic there, so any change to the",
              "results fails. Regenerating is deliberate: run `make reference`, review",
              "`git diff tests/reference`, commit with the reason.", ""]
    (REFERENCE / "README.md").write_text("\n".join(lines))
    return 0


if __name__ == "__main__":
    sys.exit(main())
