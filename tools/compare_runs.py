"""Key numbers of published (or finished) runs side by side, as a Markdown table:
`.venv/bin/python tools/compare_runs.py LABEL=RUN_DIR ... [--window LO HI]`.
Each RUN_DIR holds results/summary.json (a finished run, a published run, or a
window_results folder) and, for the contact bands, results/impact_speeds.csv.
Rows: I_total, the frictional gradient from p and from tau_w, the in-situ
alpha_p, alpha_p in the profiles' centre ring, the ring inside the wall ring
and the wall ring (results/profiles.csv), the bead centres' relative density
in the first two (summary.json bead_centres; none reach the wall ring), pp
and pw in the collision window, and pw by normal impact speed band
(pycase.post.results.impact_bands) over --window (default: each run's own
averaging window).  Numbers are the files' own, rounded by pycase.verdicts.pm."""
import argparse
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from pycase.post.results import impact_bands  # noqa: E402
from pycase.verdicts import pm, profiles_of, summary_of  # noqa: E402


RINGS = (("centre ring", 0), ("ring inside the wall ring", -2), ("wall ring", -1))


def _run(spec: str) -> tuple[str, Path]:
    label, sep, path = spec.rpartition("=")  # the label may hold "=", the path not
    if not sep:
        raise argparse.ArgumentTypeError(f"{spec!r}: expected LABEL=RUN_DIR")
    return label, Path(path)


def rows_of(run: Path, window: tuple[float, float] | None) -> dict[str, str]:
    summary = summary_of(run)
    out = {}
    p = summary["pressure"]
    out["I_total (–)"] = pm(p["I_total"], p["I_total_stderr"])
    m = summary.get("momentum_balance")
    if m:
        out["frictional gradient from p (Pa/m)"] = pm(m["frictional_gradient_Pa_m"], m["frictional_gradient_Pa_m_stderr"])
        out["from τ_w (Pa/m)"] = pm(m["frictional_gradient_from_tau_w_Pa_m"],
                                    m["frictional_gradient_from_tau_w_Pa_m_stderr"])
    if "in_situ_solids_fraction_profile_plane" in summary:
        out["in-situ α_p at the profile plane (–)"] = f"{summary['in_situ_solids_fraction_profile_plane']:.4g}"
    profile = profiles_of(run)
    # The meshes' presets differ in their number of rings: the centre ring,
    # the one inside the wall ring (the outermost that bead centres reach)
    # and the wall ring, each with its r/R
    for name, i in RINGS:
        out[f"α_p, {name} (–)"] = f"{pm(profile['alpha_p'][i], profile['alpha_p_stderr'][i])} " \
                                  f"(r/R {profile['r_over_R'][i]:.2f})"
    beads = summary.get("bead_centres")
    for name, i in RINGS[:2] if beads else ():
        out[f"bead centres, {name} (–)"] = f"{pm(beads['relative_density'][i], beads['relative_density_stderr'][i])}"
    c = summary.get("collisions") or {}
    for kind in ("pp", "pw"):
        if f"{kind}_window_per_s" in c:
            out[f"{kind} in the collision window (1/s)"] = pm(c[f"{kind}_window_per_s"], c[f"{kind}_window_per_s_stderr"])
    span = window or tuple(summary["averaging_window_s"])
    bands = impact_bands(run, span) if (run / "results" / "impact_speeds.csv").exists() else None
    for low, high, rate, err in (bands or {}).get("pw", []):
        out[f"pw {low:g}–{high:g} m/s (1/s)"] = pm(rate, err)
    return out


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("runs", nargs="+", type=_run, help="LABEL=RUN_DIR")
    parser.add_argument("--window", nargs=2, type=float, metavar=("LO", "HI"),
                        help="the window of the contact bands, s (default: each run's averaging window)")
    args = parser.parse_args(argv)
    tables = [(label, rows_of(run, tuple(args.window) if args.window else None)) for label, run in args.runs]
    names = list(dict.fromkeys(name for _, rows in tables for name in rows))
    print("| | " + " | ".join(label for label, _ in tables) + " |")
    print("|---" * (len(tables) + 1) + "|")
    for name in names:
        print(f"| {name} | " + " | ".join(rows.get(name, "–") for _, rows in tables) + " |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
