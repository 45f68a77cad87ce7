"""Judging numbers with their errors, for the reports: a value with its
standard error (`Quantity`) written to the digits its error allows, whether
a trend or an inequality is shown, contradicted or inconclusive (each step
against SIGMAS combined standard errors), a finished run's quantities as
Quantities, and the per-run table of where the solids sit.  The studies'
checks (pycase/studies/) and the report (pycase/report.py) are built on it.
"""
from __future__ import annotations

import csv
import json
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .casegen import read_config
from .post.readers import in_window, profiles_of, read_columns, summary_of
from .post.results import IMPACT_BANDS_M_S, MID_RADIUS, alpha_p_nonuniformity, area_mean, impact_bands, ring_nearest
from .validation import colebrook_gradient

SIGMAS = 2.0  # a difference counts when it exceeds this many combined standard errors
# A profile's differences count when noise alone would give ones as large
# less often than this: the chance of a normal error beyond SIGMAS (4.55 %).
# The largest of n rings' differences is not tested against SIGMAS: noise
# alone puts one of 10 rings beyond 2 sigma in 37 % of cases (1 - 0.9545^10)
P_SIGMAS = math.erfc(SIGMAS / math.sqrt(2))


@dataclass
class Quantity:
    value: float
    error: float

    def minus(self, other: "Quantity") -> "Quantity":
        return Quantity(self.value - other.value, math.hypot(self.error, other.error))


def pm(value: float, error: float, unit: str = "") -> str:
    """value ± error as a reader takes it: the error to two significant
    digits and the value to the same decimal place (33490 ± 910, not
    33490.0 ± 909.0379530030635); without an error, four significant digits."""
    if value is None or not math.isfinite(value):
        return "n/a"
    if error is None or not math.isfinite(error) or error <= 0:
        return f"{value:.4g}{unit}"
    decimals = 1 - math.floor(math.log10(error))
    if decimals <= 0:
        step = 10.0 ** -decimals
        return f"{round(value / step) * step:.0f} ± {round(error / step) * step:.0f}{unit}"
    return f"{value:.{decimals}f} ± {error:.{decimals}f}{unit}"


def pm_of(q: "Quantity", unit: str = "") -> str:
    return pm(q.value, q.error, unit)


def quantity(value, error) -> Quantity:
    v = float(value) if value not in (None, "") else math.nan
    e = float(error) if error not in (None, "") else math.nan
    return Quantity(v, e if math.isfinite(e) else 0.0)


def trend(values: list[Quantity], rising: bool = True) -> str:
    """'shown', 'contradicted' or 'inconclusive' for a monotonic trend."""
    steps = [b.minus(a) for a, b in zip(values[:-1], values[1:])]
    if any(not math.isfinite(s.value) for s in steps):
        return "inconclusive (missing values)"
    sign = 1 if rising else -1
    if all(sign * s.value > SIGMAS * s.error for s in steps):
        return "shown"
    if any(-sign * s.value > SIGMAS * s.error for s in steps):
        return "contradicted"
    return "inconclusive"


def greater(a: Quantity, b: Quantity) -> str:
    """a > b?"""
    return trend([b, a], rising=True)


def all_of(verdicts: list[str]) -> str:
    """A statement made of parts: shown if every part is, contradicted if any
    part is, inconclusive otherwise."""
    if all(v == "shown" for v in verdicts):
        return "shown"
    return "contradicted" if "contradicted" in verdicts else "inconclusive"


def change(a: Quantity, b: Quantity) -> str:
    """(a - b)/b in %, with its error."""
    if not (math.isfinite(a.value) and math.isfinite(b.value)) or b.value == 0:
        return "n/a"
    d = a.minus(b)
    text = pm(d.value / b.value * 100, d.error / abs(b.value) * 100, " %")
    return text if text.startswith("-") else "+" + text


def profile_q(prof, name, i) -> Quantity:
    return quantity(prof[name][i], prof[f"{name}_stderr"][i])


def area_mean_q(prof, name) -> Quantity:
    return Quantity(*area_mean(prof[name], prof[f"{name}_stderr"]))


def common_area_means_q(profs: list, name) -> list[Quantity]:
    """Each profile's area mean over the rings where every one of them has a
    value: smaller beads reach a wall ring larger ones cannot, and a mean
    over different rings would compare different parts of the pipe."""
    common = np.logical_and.reduce([np.isfinite(np.asarray(p[name], dtype=float)) for p in profs])
    return [Quantity(*area_mean(np.where(common, p[name], np.nan), p[f"{name}_stderr"])) for p in profs]


def wall_gradient_q(prof, name) -> tuple[Quantity, float]:
    """The profile's radial gradient next to the wall, -d(name)/d(r/R),
    between its two outermost rings with values (the particles' wall ring may
    hold none), and the r/R between them; positive when it falls towards the
    wall."""
    ok = [i for i in range(len(prof["r_over_R"])) if math.isfinite(prof[name][i])]
    if len(ok) < 2:
        return Quantity(math.nan, 0.0), math.nan
    i, j = ok[-2], ok[-1]
    dr = prof["r_over_R"][j] - prof["r_over_R"][i]
    step = profile_q(prof, name, i).minus(profile_q(prof, name, j))
    return Quantity(step.value / dr, step.error / dr), (prof["r_over_R"][i] + prof["r_over_R"][j]) / 2


def nonuniformity_q(prof) -> Quantity:
    """The rings' alpha_p coefficient of variation (post.results.alpha_p_nonuniformity)."""
    return Quantity(*alpha_p_nonuniformity(prof["alpha_p"], prof["alpha_p_stderr"]))


def pressure_q(summary, key) -> Quantity:
    p = summary["pressure"]
    return quantity(p.get(key), p.get(f"{key}_stderr"))


def collision_q(summary, key) -> Quantity:
    c = summary.get("collisions") or {}
    return quantity(c.get(f"{key}_per_s"), c.get(f"{key}_per_s_stderr"))


def slurry_estimate(run_dir: Path) -> dict | None:
    """The vertical-slurry engineering estimate of a run's I_total: the
    water column, water alone's friction at U_f (Colebrook, smooth pipe) and
    the in-situ solids' buoyant weight, each over rho_f g:
    I = 1 + f rho_f U_f^2/(2 D rho_f g) + alpha_s (rho_p - rho_f)/rho_f,
    alpha_s the solids volume between the pressure planes over the slab's
    (the momentum balance's).  None for a run without that balance."""
    summary, cfg = summary_of(run_dir), read_config(run_dir)
    m, p = summary.get("momentum_balance"), summary["pressure"]
    if not m or "solids_volume_m3" not in m or "water_column_Pa" not in p:
        return None  # post-processed before the momentum balance or the planes were recorded
    rho_g = p["water_column_Pa"] / (p["z_high_m"] - p["z_low_m"])  # the run's own rho_f g
    friction = colebrook_gradient(cfg)
    alpha_s = m["solids_volume_m3"] / (m["area_m2"] * m["length_m"])
    parts = {"water_column": 1.0, "water_friction": friction / rho_g,
             "solids_weight": alpha_s * (cfg.material.rho_p - cfg.rho_f) / cfg.rho_f}
    return {**parts, "in_situ_solids_fraction": alpha_s, "I_total": sum(parts.values())}


def collision_onset(run_dir: Path, reach: float = 0.8) -> tuple[float | None, float | None]:
    """When particle-particle collisions begin in the pressure window (the
    start of the first interval of results/collisions.csv with one) and when
    they have risen to their steady rate (the start of the first interval
    whose rate reaches `reach` of the averaging window's mean: a single
    crossing, where "every interval near the mean from then on" would be
    broken by the 0.05 s intervals' own noise, about 7 % at 4,000 a
    second); None where there is none."""
    c = read_columns(run_dir / "results" / "collisions.csv")
    start, end, pp = c["t_start_s"], c["t_end_s"], c["pp_window"]
    rate = pp / (end - start)
    first = next((float(t) for t, n in zip(start, pp) if n > 0), None)
    window = summary_of(run_dir)["averaging_window_s"]
    inside = in_window(start, *window) & in_window(end, *window)
    if first is None or not inside.any() or rate[inside].mean() <= 0:
        return first, None
    risen = np.nonzero(rate >= reach * rate[inside].mean())[0]
    return first, float(start[risen[0]])


def not_at_the_plane(runs: dict[str, dict]) -> str | None:
    """Which runs ({label: summary}) had no particles at the profile plane for
    part of the averaging window (so their profiles and collision rates
    describe the particle front or the water alone); None when all had.  A
    summary without the record (post-processed before it existed) counts as
    having them."""
    missing = []
    for label, summary in runs.items():
        record = summary.get("profile_plane_particles")
        if record and not record["present_throughout_window"]:
            first = record["first_sample_with_particles_s"]
            missing.append(f"{label} (first at {first:g} s)" if first is not None else f"{label} (none by the end)")
    if not missing:
        return None
    return "no particles at the profile plane for the whole averaging window: " + ", ".join(missing)


# How far the profile plane's bead count must rise from the averaging
# window's first half to its second to call the pipe still filling there:
# 3 combined standard errors, not SIGMAS, because the check runs on every run
# of a study and a steady run would be flagged at 2 in one case of 44
# (one-sided), at 3 in one of 740; a pipe filling during the window rises by
# far more (quick's 0.6 s runs: 136 -> 172 beads over 0.1 s at C_v 5 %)
FILLING_SIGMAS = 3.0


def plane_filling(record: dict) -> tuple[Quantity, Quantity] | None:
    """The mean bead count at the profile plane over the first and the
    second half of the averaging window (profile_plane_particles'
    window_counts), each with its standard error: the larger of the samples'
    own scatter and a Poisson count's (the square root of the mean over the
    samples; it stands in where a half has too few samples for its scatter
    to say anything).  None with fewer than two samples."""
    counts = np.asarray(record.get("window_counts") or [], dtype=float)
    half = len(counts) // 2
    if half < 1:
        return None

    def mean_of(part: np.ndarray) -> Quantity:
        scatter = part.std(ddof=1) / math.sqrt(len(part)) if len(part) > 1 else 0.0
        return Quantity(float(part.mean()), max(scatter, math.sqrt(part.mean() / len(part))))

    return mean_of(counts[:half]), mean_of(counts[-half:])


def still_filling(runs: dict[str, dict]) -> str | None:
    """Which runs ({label: summary}) were still filling at the profile plane
    during the averaging window (its bead count rising from the window's
    first half to its second by more than FILLING_SIGMAS combined errors), so
    that their window averages part of the pipe's filling; None when none
    was.  The paper's U_f 1.5 m/s run is the one at risk: its first beads
    reach the plane at about 1.6 s, against a window from 2 s."""
    rising = []
    for label, summary in runs.items():
        halves = plane_filling(summary.get("profile_plane_particles") or {})
        if halves is None:
            continue
        first, second = halves
        step = second.minus(first)
        if step.value > FILLING_SIGMAS * step.error:
            rising.append(f"{label} ({pm_of(first)} beads in the window's first half, {pm_of(second)} "
                          f"in its second)")
    if not rising:
        return None
    return ("still filling at the profile plane during the averaging window, to be extended with "
            "run-case run --resume RUN_DIR --end-time S: " + ", ".join(rising))


def window_problems(runs: dict[str, dict]) -> str | None:
    """Why the averaging window of some of `runs` ({label: summary}) does not
    describe the developed flow (no particles at the plane for part of it,
    or the pipe still filling there), as a report's evidence; None when
    every run's does."""
    found = [why for why in (not_at_the_plane(runs), still_filling(runs)) if why]
    return "; ".join(found) or None


def finished_runs(folder: Path) -> dict[str, dict]:
    """summary.csv's lines of the runs with results, by run name (failed,
    interrupted or not started ones have none)."""
    with open(folder / "summary.csv") as f:
        return {line["run"]: line for line in csv.DictReader(f) if line["status"] in ("done", "skipped")}


# A run's status as a report says it: "skipped" in the tables means the
# study found the run finished by an earlier invocation, which a reader
# would take for a run that never ran
STATUS_WORDS = {"skipped": "done (earlier)"}


def status_words(status: str) -> str:
    return STATUS_WORDS.get(status, status)


def without_results(folder: Path, runs) -> str:
    """Which of `runs` (summary.csv's run names) have no results and why, as
    a report's evidence: "no results: row1 not run, row3 failed"."""
    with open(Path(folder) / "summary.csv") as f:
        status = {line["run"]: line["status"] for line in csv.DictReader(f)}
    lacking = [f"{run} {status_words(status.get(run, 'missing'))}" for run in dict.fromkeys(runs)
               if status.get(run) not in ("done", "skipped")]
    return "no results: " + ", ".join(lacking)


def study_record(folder: Path) -> dict:
    path = Path(folder) / "study.json"
    return json.loads(path.read_text()) if path.exists() else {}


def labelled(*pairs, unit="") -> str:
    return ", ".join(f"{label} {pm_of(q, unit)}" for label, q in pairs)


# u_RMS rings of the modulation study's comparisons: (what, how to get it)
U_RMS_RINGS = (
    ("area mean", lambda p: area_mean_q(p, "u_rms_m_s")),
    ("centre ring", lambda p: profile_q(p, "u_rms_m_s", 0)),
    ("mid-radius ring", lambda p: profile_q(p, "u_rms_m_s", ring_nearest(p["r_over_R"], MID_RADIUS))),
    ("wall ring", lambda p: profile_q(p, "u_rms_m_s", -1)),
)


# The water-alone run beside a study's particle runs (studies.base.water_run
# names it so; one per U_f is WATER_RUN-uf<U_f>): what u_RMS is set against
WATER_RUN = "water"


def is_water_run(name: str) -> bool:
    return name == WATER_RUN or name.startswith(WATER_RUN + "-")


def water_of(lines: dict, uf: float) -> str | None:
    """The water run at the case's U_f, if it ran."""
    for name in lines:
        if is_water_run(name) and float(lines[name]["uf_m_s"]) == uf:
            return name
    return None


def _shape_row(line: dict, water: dict[str, np.ndarray] | None, profiles: dict[str, np.ndarray]) -> list[str]:
    """One run's line of the shape table: alpha_p centre/wall and its peak
    radius, pw/pp (summary.csv), and u_RMS against water alone."""
    def column(key):
        v = line.get(key)
        return "" if v in (None, "") else pm_of(quantity(v, line.get(f"{key}_stderr")))

    row = [line["run"], column("alpha_p_centre_to_wall"), column("alpha_p_peak_r_over_R"), column("pw_over_pp")]
    for _, get in U_RMS_RINGS:
        q = get(profiles)
        text = pm_of(q)
        if water is not None and not is_water_run(line["run"]):
            text += f" ({change(q, get(water))})"
        row.append(text)
    return row


def shape_table(folder: Path) -> list[str]:
    """The per-run table of a lift or modulation study (issue: the studies'
    reports): where the solids sit, the collision ratio and u_RMS, each with
    its error; u_RMS also against water alone where the study has it."""
    lines = finished_runs(folder)
    water_names = [n for n in lines if is_water_run(n)]
    header = ["run", "α_p centre / wall ring", "α_p peak ring r/R", "pw / pp"] + \
        [f"u_RMS {ring} (m/s)" + (" (against water)" if water_names else "") for ring, _ in U_RMS_RINGS]
    rows = []
    for name, line in lines.items():
        water = water_of(lines, float(line["uf_m_s"])) if water_names else None
        rows.append(_shape_row(line, profiles_of(folder / water) if water else None, profiles_of(folder / name)))
    return markdown_table(header, rows)


def impact_table(folder: Path) -> list[str]:
    """The per-run table of contact starts in the collision window by normal
    impact speed (post.results.impact_bands), pw and pp, over each run's
    averaging window; empty when no run has its impact_speeds.csv (runs
    from before impacts were counted)."""
    limits = ["0", *(f"{e:g}" for e in IMPACT_BANDS_M_S)]
    heads = [f"{a}–{b} m/s (1/s)" for a, b in zip(limits, limits[1:])] + [f"≥ {limits[-1]} m/s (1/s)"]
    rows = []
    for name in finished_runs(folder):
        summary = summary_of(folder / name)
        bands = impact_bands(folder / name, tuple(summary["averaging_window_s"]))
        if bands is None or (summary.get("inputs") or {}).get("cv") == 0:
            continue
        for kind, what in (("pw", "particle-wall"), ("pp", "particle-particle")):
            rows.append([name, what] + [pm(rate, err) for _, _, rate, err in bands[kind]])
    return markdown_table(["run", "contacts"] + heads, rows) if rows else []


def bead_centre_table(folder: Path) -> list[str]:
    """The per-run table of where the bead centres are (summary.json
    bead_centres, post.results.bead_centre_profile): each ring's count of
    bead centres in the profile slab over the mean ring's; empty when no run
    has them (runs post-processed before they were counted)."""
    rows, rings = [], None
    for name in finished_runs(folder):
        beads = summary_of(folder / name).get("bead_centres")
        if not beads:
            continue
        rings = rings or beads["r_over_R"]
        rows.append([name, f"{beads['beads_per_sample']:.0f}"] +
                    [pm(m, e) for m, e in zip(beads["relative_density"], beads["relative_density_stderr"])])
    return markdown_table(["run", "beads a sample"] + [f"r/R {r:.2f}" for r in rings], rows) if rows else []


def figure_links(folder: Path, base: Path) -> list[str]:
    """Markdown links to the PNG figures in `folder`, relative to `base` (where report.md lies)."""
    return [f"![{p.stem}]({p.relative_to(base).as_posix()})" for p in sorted(folder.glob("*.png"))]


def markdown_table(header: list[str], rows: list[list]) -> list[str]:
    out = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    out += ["| " + " | ".join(str(v) for v in row) + " |" for row in rows]
    return out
