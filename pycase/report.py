"""`run-case report DIR`: a Markdown report (report.md beside its PNG figures)
of one run, the Table 2 matrix, the lift or modulation study, or a mesh or
time study.  For a study it checks the
paper's conclusions (docs/models.md, What the paper concludes) against the numbers: a trend counts as
shown when each step of it exceeds twice the combined standard error, as
contradicted when a step goes the other way by that much, and as
inconclusive otherwise.  Nothing in the verdicts is written by hand.
"""
from __future__ import annotations

import csv
import json
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .atomic import atomic_write
from .post.readers import read_columns
from .post.results import MID_RADIUS, area_mean, ring_nearest
from .studies import AGAINST_THE_LAST, P_SIGMAS, SIGMAS, TABLE2_GROUPS


# A convergence study's heading and the reference its runs are set against
# (the plan's last run), by its study.json's kind: the studies of
# studies.AGAINST_THE_LAST and the time study; folders written before
# study.json existed are told by their first run's name
CONVERGENCE_KINDS = {"time": ("Simulated-time", "the longest time"),
                     **{s.kind: (s.heading, s.reference) for s in AGAINST_THE_LAST.values()}}
CONVERGENCE_RUN_PREFIXES = (("mesh", "mesh"), ("dt-", "coupling"), ("dem-", "loop"))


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


def _pm(q: "Quantity", unit: str = "") -> str:
    return pm(q.value, q.error, unit)


def _q(value, error) -> Quantity:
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


def _profiles(run_dir: Path) -> dict[str, np.ndarray]:
    return read_columns(run_dir / "results" / "profiles.csv")


def _summary(run_dir: Path) -> dict:
    return json.loads((run_dir / "results" / "summary.json").read_text())


def _profile_q(prof, name, i) -> Quantity:
    return _q(prof[name][i], prof[f"{name}_stderr"][i])


def _area_mean_q(prof, name) -> Quantity:
    return Quantity(*area_mean(prof[name], prof[f"{name}_stderr"]))


def _pressure_q(summary, key) -> Quantity:
    p = summary["pressure"]
    return _q(p.get(key), p.get(f"{key}_stderr"))


def _collision_q(summary, key) -> Quantity:
    c = summary.get("collisions") or {}
    return _q(c.get(f"{key}_per_s"), c.get(f"{key}_per_s_stderr"))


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


def table2_checks(folder: Path) -> list[tuple[str, str, str]]:
    """(conclusion, evidence, verdict) for docs/models.md, What the paper concludes, items 2-4."""
    with open(folder / "summary.csv") as f:
        lines = {int(line["row"]): line for line in csv.DictReader(f)}
    # only runs with results (failed, interrupted or not started ones have none)
    runs = {row: folder / line["run"] for row, line in lines.items() if line["status"] in ("done", "skipped")}
    checks = []

    def group(name):
        rows = TABLE2_GROUPS[name][0]
        if not all(row in runs for row in rows):
            return None
        return [(_summary(runs[row]), _profiles(runs[row])) for row in rows]

    def evidence(values: list[Quantity], unit="") -> str:
        return " → ".join(_pm(q, unit) for q in values)

    judged = {}  # the groups whose runs all have results with particles at the plane
    for name, what in (("cv", "C_v 1 → 2.5 → 5 %"), ("uf", "U_f 1.5 → 3 → 4.5 m/s"), ("dp", "d 1 → 1.5 → 2 mm")):
        data = group(name)
        if data is None:
            checks.append((f"{what}: trends", "runs missing or failed", "inconclusive"))
            continue
        absent = not_at_the_plane({f"row {row}": s for row, (s, _) in zip(TABLE2_GROUPS[name][0], data)})
        if absent:
            checks.append((f"{what}: trends", absent, "inconclusive"))
            continue
        judged[name] = data
        i_total = [_pressure_q(s, "I_total") for s, _ in data]
        centre = [_profile_q(p, "alpha_p", 0) for _, p in data]
        pp = [_collision_q(s, "pp_window") for s, _ in data]
        pw = [_collision_q(s, "pw_window") for s, _ in data]
        if name == "cv":
            checks += [
                (f"{what}: I rises", evidence(i_total), trend(i_total)),
                (f"{what}: solids fraction at the centre rises", evidence(centre), trend(centre)),
                (f"{what}: u_RMS falls (area mean)", evidence([_area_mean_q(p, "u_rms_m_s") for _, p in data], " m/s"),
                 trend([_area_mean_q(p, "u_rms_m_s") for _, p in data], rising=False)),
                (f"{what}: particle-particle collisions rise", evidence(pp, " /s"), trend(pp)),
            ]
        elif name == "uf":
            near_wall = [_profile_q(p, "u_rms_m_s", -1) for _, p in data]
            checks += [
                (f"{what}: I rises", evidence(i_total), trend(i_total)),
                (f"{what}: u_RMS near the wall rises", evidence(near_wall, " m/s"), trend(near_wall)),
                (f"{what}: solids fraction at the centre rises", evidence(centre), trend(centre)),
                (f"{what}: particle-particle collisions rise", evidence(pp, " /s"), trend(pp)),
            ]
        else:
            up = [_area_mean_q(p, "Uz_particle_m_s") for _, p in data]
            checks += [
                (f"{what}: particle-particle collisions fall", evidence(pp, " /s"), trend(pp, rising=False)),
                (f"{what}: particle axial velocity falls (area mean)", evidence(up, " m/s"), trend(up, rising=False)),
                (f"{what}: higher centre peak of the solids fraction", evidence(centre), trend(centre)),
            ]
        checks.append((f"{what}: wall collisions ≪ particle-particle (largest case)",
                       f"pw {_pm(pw[-1], ' /s')}, pp {_pm(pp[-1], ' /s')}",
                       greater(pp[-1], pw[-1])))
    ranges = {}
    for name, data in judged.items():
        values = [_pressure_q(s, "I_total") for s, _ in data]
        high = max(values, key=lambda q: q.value)
        low = min(values, key=lambda q: q.value)
        ranges[name] = high.minus(low)
    what = "I changes most with U_f, least with d (range of I over each group)"
    if len(ranges) == 3:
        order = [ranges["dp"], ranges["cv"], ranges["uf"]]
        checks.append((what, ", ".join(f"{k}: {_pm(q)}" for k, q in ranges.items()),
                       trend(order)))
    else:
        checks.append((what, "a group has runs missing, failed or without particles at the profile plane",
                       "inconclusive"))
    return checks


def _finished_runs(folder: Path) -> dict[str, dict]:
    """summary.csv's lines of the runs with results, by run name (failed,
    interrupted or not started ones have none)."""
    with open(folder / "summary.csv") as f:
        return {line["run"]: line for line in csv.DictReader(f) if line["status"] in ("done", "skipped")}


def _ev(*pairs, unit="") -> str:
    return ", ".join(f"{label} {_pm(q, unit)}" for label, q in pairs)


# The lift study's run names (studies.LIFT_STUDY_SETS); Loth's mean-slip run
# is judged where it ran (folders from before it was planned have none)
LOTH_RUNS = {"lift-loth": "Loth (instantaneous slip)", "lift-loth-mean-slip": "Loth (mean slip)"}


def lift_checks(folder: Path) -> list[tuple[str, str, str]]:
    """docs/models.md, What the paper concludes, item 1, for each Loth reading."""
    lines = _finished_runs(folder)
    if not {"lift-none", "lift-saffman-magnus", "lift-loth"} <= set(lines):
        return [("lift comparison", "runs missing or failed", "inconclusive")]
    prof = {name: _profiles(folder / name) for name in lines}
    absent = not_at_the_plane({f"run {name}": _summary(folder / name) for name in lines})
    if absent:
        return [("lift comparison", absent, "inconclusive")]

    def centre(name):
        return _profile_q(prof[name], "alpha_p", 0)

    def wall(name):
        return _profile_q(prof[name], "alpha_p", -1)

    checks = []
    for name, loth in LOTH_RUNS.items():
        if name not in lines:
            continue
        checks += [
            (f"{loth}: solids fraction peaks at the centre (centre > wall ring)",
             _ev(("centre", centre(name)), ("wall", wall(name))), greater(centre(name), wall(name))),
            (f"{loth} gives a more central peak than Saffman + Magnus (centre ring)",
             _ev(("Loth", centre(name)), ("Saffman-Magnus", centre("lift-saffman-magnus"))),
             greater(centre(name), centre("lift-saffman-magnus"))),
            (f"Without lift the centre peak is missing (centre lower than with {loth})",
             _ev(("none", centre("lift-none")), ("Loth", centre(name))), greater(centre(name), centre("lift-none"))),
            (f"Without lift the wall value is too high (higher than with {loth})",
             _ev(("none", wall("lift-none")), ("Loth", wall(name))), greater(wall("lift-none"), wall(name))),
        ]
    return checks


def _change(a: Quantity, b: Quantity) -> str:
    """(a - b)/b in %, with its error."""
    if not (math.isfinite(a.value) and math.isfinite(b.value)) or b.value == 0:
        return "n/a"
    d = a.minus(b)
    text = pm(d.value / b.value * 100, d.error / abs(b.value) * 100, " %")
    return text if text.startswith("-") else "+" + text


# u_RMS rings of the modulation study's comparisons: (what, how to get it)
U_RMS_RINGS = (
    ("area mean", lambda p: _area_mean_q(p, "u_rms_m_s")),
    ("centre ring", lambda p: _profile_q(p, "u_rms_m_s", 0)),
    ("mid-radius ring", lambda p: _profile_q(p, "u_rms_m_s", ring_nearest(p["r_over_R"], MID_RADIUS))),
    ("wall ring", lambda p: _profile_q(p, "u_rms_m_s", -1)),
)
MODULATION_SETS = ("modulation-on", "modulation-on-mean-slip")


def _modulation_cases(folder: Path) -> list[tuple[str, str]]:
    """(prefix of the case's run names, its title): "" for a one-case study,
    rowN- for each row of a study over Table 2 rows (study.json)."""
    record = _study_record(folder)
    rows = record.get("rows") or []
    return [(f"row{row}-", f"row {row}: ") for row in rows] or [("", "")]


def _water_of(lines: dict, uf: float) -> str | None:
    """The water run at the case's U_f, if it ran."""
    for name in lines:
        if name.startswith("water") and float(lines[name]["uf_m_s"]) == uf:
            return name
    return None


def modulation_checks(folder: Path) -> list[tuple[str, str, str]]:
    """What Crowe's modulation (docs/models.md, Turbulence modulation) changes,
    for each case and each Re_p reading: each quantity on against off, and
    u_RMS against water alone, with whether the difference exceeds SIGMAS
    combined standard errors.  Over Table 2 rows 1-3, whether u_RMS falls
    with C_v for each reading: the paper's conclusion 2 (docs/models.md, What
    the paper concludes) needs it to."""
    lines = _finished_runs(folder)
    checks = []
    data = {name: (_summary(folder / name), _profiles(folder / name)) for name in lines}
    absent = not_at_the_plane({f"run {name}": s for name, (s, _) in data.items() if not name.startswith("water")})
    if absent:
        return [("modulation comparison", absent, "inconclusive")]

    def compare(what, a_name, b_name, get, unit="", words=("higher", "lower")):
        a, b = get(*data[a_name]), get(*data[b_name])
        verdict = {"shown": words[0], "contradicted": words[1]}.get(greater(a, b), "same within the noise")
        return (what, f"{_pm(a, unit)} against {_pm(b, unit)} "
                      f"({_change(a, b)})", verdict)

    for prefix, title in _modulation_cases(folder):
        off = prefix + "modulation-off"
        ons = [prefix + name for name in MODULATION_SETS if prefix + name in lines]
        if off not in lines or not ons:
            checks.append((f"{title}modulation on against off", "runs missing or failed", "inconclusive"))
            continue
        water = _water_of(lines, float(lines[off]["uf_m_s"]))
        for name in [off] + ons:
            label = name[len(prefix):]
            for ring, get in U_RMS_RINGS:
                if water:
                    checks.append(compare(f"{title}u_RMS ({ring}), {label} against water alone", name, water,
                                          lambda s, p, get=get: get(p), " m/s"))
        for on in ons:
            label = on[len(prefix):]
            for what, get, unit in (
                    ("u_RMS (area mean)", lambda s, p: _area_mean_q(p, "u_rms_m_s"), " m/s"),
                    ("solids fraction at the centre ring", lambda s, p: _profile_q(p, "alpha_p", 0), ""),
                    ("water axial velocity at the centre ring", lambda s, p: _profile_q(p, "Uz_fluid_m_s", 0), " m/s"),
                    ("particle axial velocity (area mean)", lambda s, p: _area_mean_q(p, "Uz_particle_m_s"), " m/s"),
                    ("I_total", lambda s, p: _pressure_q(s, "I_total"), ""),
                    ("particle-particle collisions", lambda s, p: _collision_q(s, "pp_window"), " /s"),
                    ("particle-wall collisions", lambda s, p: _collision_q(s, "pw_window"), " /s")):
                checks.append(compare(f"{title}{what}, {label} against off", on, off, get, unit,
                                      ("higher with modulation", "lower with modulation")))
    cases = _modulation_cases(folder)
    if len(cases) > 1:
        for name in ("modulation-off",) + MODULATION_SETS:
            runs = [prefix + name for prefix, _ in cases]
            what = f"u_RMS (area mean) falls with C_v, {name} (" + " → ".join(
                f"C_v {float(lines[r]['cv']) * 100:g} %" if r in lines else r for r in runs) + ")"
            if not all(r in lines for r in runs):
                checks.append((what, "runs missing or failed", "inconclusive"))
                continue
            values = [_area_mean_q(data[r][1], "u_rms_m_s") for r in runs]
            checks.append((what, " → ".join(_pm(q) for q in values) + " m/s",
                           trend(values, rising=False)))
    return checks


# A study's summary.csv as the report shows it: column head (with its unit),
# the column, and how the value is written (the error's column beside it)
SUMMARY_TABLE = (
    ("row", "row", None), ("run", "run", None), ("status", "status", None),
    ("C_v (%)", "cv", lambda v: f"{float(v) * 100:g}"), ("U_f (m/s)", "uf_m_s", lambda v: f"{float(v):g}"),
    ("d (mm)", "dp_mm", lambda v: f"{float(v):g}"), ("lift", "lift", None), ("lift slip", "lift_slip", None),
    ("modulation", "turbulence_modulation", None), ("modulation slip", "modulation_slip", None),
    ("I_total (–)", "I_total", "stderr"), ("I_excess (–)", "I_excess", "stderr"),
    ("pp (1/s)", "pp_window_per_s", "stderr"), ("pw (1/s)", "pw_window_per_s", "stderr"),
    ("pp impacts (1/s)", "pp_window_impacts_per_s", "stderr"), ("pw impacts (1/s)", "pw_window_impacts_per_s", "stderr"),
)


def _summary_table(table: list[dict]) -> tuple[list[str], list[list[str]]]:
    def cell(line, key, how):
        v = line.get(key, "")
        if v in (None, "") or how is None:
            return v or ""
        if how == "stderr":
            return _pm(_q(v, line.get(f"{key}_stderr")))
        return how(v)

    return ([head for head, _, _ in SUMMARY_TABLE],
            [[cell(line, key, how) for _, key, how in SUMMARY_TABLE] for line in table])


def _study_record(folder: Path) -> dict:
    path = Path(folder) / "study.json"
    return json.loads(path.read_text()) if path.exists() else {}


def _shape_row(line: dict, water: dict[str, np.ndarray] | None, profiles: dict[str, np.ndarray]) -> list[str]:
    """One run's line of the shape table: alpha_p centre/wall and its peak
    radius, pw/pp (summary.csv), and u_RMS against water alone."""
    def column(key):
        v = line.get(key)
        return "" if v in (None, "") else _pm(_q(v, line.get(f"{key}_stderr")))

    row = [line["run"], column("alpha_p_centre_to_wall"), column("alpha_p_peak_r_over_R"), column("pw_over_pp")]
    for _, get in U_RMS_RINGS:
        q = get(profiles)
        text = _pm(q)
        if water is not None and line["run"] != "water" and not line["run"].startswith("water-"):
            text += f" ({_change(q, get(water))})"
        row.append(text)
    return row


def shape_table(folder: Path) -> list[str]:
    """The per-run table of a lift or modulation study (issue: the studies'
    reports): where the solids sit, the collision ratio and u_RMS, each with
    its error; u_RMS also against water alone where the study has it."""
    lines = _finished_runs(folder)
    water_names = [n for n in lines if n.startswith("water")]
    header = ["run", "α_p centre / wall ring", "α_p peak ring r/R", "pw / pp"] + \
        [f"u_RMS {ring} (m/s)" + (" (against water)" if water_names else "") for ring, _ in U_RMS_RINGS]
    rows = []
    for name, line in lines.items():
        water = _water_of(lines, float(line["uf_m_s"])) if water_names else None
        rows.append(_shape_row(line, _profiles(folder / water) if water else None, _profiles(folder / name)))
    return _table(header, rows)


def _figures(folder: Path, base: Path) -> list[str]:
    return [f"![{p.stem}]({p.relative_to(base).as_posix()})" for p in sorted(folder.glob("*.png"))]


def _convergence_row(line: dict) -> list[str]:
    """A convergence.csv line as the report shows it: differences in % with
    their errors, profiles with their p over the rings; blank where the line
    has none (a run not finished, or no reference yet)."""
    def number(key, fmt):
        return format(float(line[key]), fmt) if line.get(key) not in (None, "") else ""

    def percent(key):  # two decimals below 1 %: the velocities differ by hundredths of a percent
        v = float(line[key]) if line.get(key) not in (None, "") else math.nan
        return "" if not math.isfinite(v) else f"{100 * v:.1f} %" if abs(v) >= 0.01 else f"{100 * v:.2f} %"

    def difference(name, with_p=False):
        d = percent(f"d_{name}")
        if not d:
            return ""
        p = number(f"p_{name}", ".2g") if with_p else ""
        return f"{d} ± {percent(f'd_{name}_stderr')}" + (f" (p {p})" if p else "")

    i_total = number("I_total", ".4f")
    return [line["run"], line["status"], line.get("n_cells", ""), line.get("dt_cfd_s", ""), line.get("end_time_s", ""),
            line.get("averaging_window_s", ""), f"{i_total} ± {number('I_total_stderr', '.4f')}" if i_total else "",
            difference("I_total"), difference("alpha_p", True), difference("alpha_p_mean"),
            difference("Uz_fluid_m_s", True), difference("Uz_particle_m_s", True), difference("u_rms_m_s", True),
            difference("pp_window_per_s"), difference("pw_window_per_s"),
            line.get("within_paper_3_percent", ""), line.get("verdict", "")]


def _momentum_row(line: dict) -> list[str]:
    """A convergence.csv line's momentum columns (studies.MOMENTUM_COLUMNS) as the report shows them."""
    def number(key):
        return float(line[key]) if line.get(key) not in (None, "") else None

    return [line["run"], pm(number("frictional_gradient_Pa_m"), number("frictional_gradient_Pa_m_stderr")),
            pm(number("tau_w_Pa"), number("tau_w_Pa_stderr")), pm(number("momentum_residual_fraction"), None),
            pm(number("in_situ_solids_fraction"), None), pm(number("mean_slip_velocity_m_s"), None)]


def _table(header: list[str], rows: list[list]) -> list[str]:
    out = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    out += ["| " + " | ".join(str(v) for v in row) + " |" for row in rows]
    return out


def report(path: Path) -> Path:
    """Write report.md for a run directory or a study folder; return its path."""
    path = Path(path)
    lines: list[str] = []
    if (path / "case.json").exists():
        s = _summary(path)
        inputs, p = s["inputs"], s["pressure"]
        lines += [f"# Run {path.name}", "",
                  f"C_v {inputs['cv'] * 100:g} %, U_f {inputs['uf_m_s']:g} m/s, d {inputs['dp_m'] * 1e3:g} mm, "
                  f"preset {inputs['preset']}; simulated {s['simulated_time_s']:g} s, averaged over "
                  f"{s['averaging_window_s'][0]:g}–{s['averaging_window_s'][1]:g} s; commit {s.get('git_commit')}", ""]
        c = s.get("collisions") or {}
        m = s.get("momentum_balance") or {}

        def value(group, key, unit=""):
            return pm(group.get(key), group.get(f"{key}_stderr"), unit)

        rows = [["static pressure drop Δp", value(p, "dp_Pa", " Pa")],
                ["I_total = Δp/(ρ g ΔL) (–)", value(p, "I_total")],
                ["I_excess, the water column removed (–)", value(p, "I_excess")],
                ["particles injected / in the pipe", f"{s['particles']['injected']} / {s['particles']['in_pipe']}"]]
        if m:
            rows += [["frictional pressure gradient", value(m, "frictional_gradient_Pa_m", " Pa/m")],
                     ["wall shear stress τ_w", value(s, "tau_w_Pa", " Pa")],
                     ["momentum balance residual / pressure force (–)",
                      pm(s.get("momentum_residual_fraction"), None)]]
        if inputs["cv"] > 0:  # water alone has no solids and no slip
            rows += [["in-situ solids fraction at the profile plane (–)",
                      pm(s.get("in_situ_solids_fraction_profile_plane"), None)],
                     ["mean slip velocity", pm(s.get("mean_slip_velocity_m_s"), None, " m/s")]]
        if c:
            rows += [["particle-particle collisions in the window", value(c, "pp_window_per_s", " 1/s")],
                     ["particle-wall collisions in the window", value(c, "pw_window_per_s", " 1/s")]]
            if "pp_window_impacts_per_s" in c:  # docs/models.md, Contacts: What a collision is
                speed = f"{c['impact_speed_m_s'] * 1e3:.3g} mm/s"
                rows += [[f"particle-particle impacts above {speed}", value(c, "pp_window_impacts_per_s", " 1/s")],
                         [f"particle-wall impacts above {speed}", value(c, "pw_window_impacts_per_s", " 1/s")]]
        lines += _table(["quantity", "value ± standard error"], rows) + [""]
        # report.md lies in results/, beside figures/: the links start there
        lines += _figures(path / "results" / "figures", path / "results")
        out = path / "results" / "report.md"
    elif (path / "summary.csv").exists():
        with open(path / "summary.csv") as f:
            table = list(csv.DictReader(f))
        # study.json names the study; folders written before it existed are told by their runs' names
        study = _study_record(path).get("study") or (
            "table2" if any(line["row"] for line in table) else
            "modulation" if all(line["run"].startswith("modulation-") for line in table) else "lift")
        conclusions = "The paper's conclusions (docs/models.md, What the paper concludes)"
        if study == "table2":
            title, checks, heading = "Table 2 matrix", table2_checks(path), conclusions
            columns = ["conclusion", "these results", "verdict"]
        elif study == "modulation":
            title, checks, heading = ("Turbulence modulation study", modulation_checks(path),
                                      "What the modulation changes (each reading against off, and against water)")
            columns = ["quantity", "these results", "difference"]
        else:
            title, checks, heading = "Lift study", lift_checks(path), conclusions
            columns = ["conclusion", "these results", "verdict"]
        lines += [f"# {title}: {path.name}", "",
                  f"SIGMAS = {SIGMAS:g}: a step of a trend counts when it exceeds {SIGMAS:g} combined standard "
                  "errors (batch means).", ""]
        lines += _table(*_summary_table(table)) + [""]
        if study in ("lift", "modulation"):
            lines += ["## Where the solids sit, how they collide, how turbulent the water is", "",
                      "α_p centre / wall: the centre ring's solids fraction over the wall ring's (> 1: a centre "
                      "peak). The peak ring's r/R has the spread of the peak over profiles drawn within the rings' "
                      "errors. u_RMS = √(2k/3) on the rings; in brackets its change against water alone at the same "
                      f"U_f. The mid-radius ring is the one nearest r/R = {MID_RADIUS:g}.", ""]
            lines += shape_table(path) + [""]
        lines += [f"## {heading}", ""]
        lines += _table(columns, [list(c) for c in checks]) + [""]
        lines += _figures(path / "figures", path)
        out = path / "report.md"
    elif (path / "convergence.csv").exists():
        with open(path / "convergence.csv") as f:
            table = list(csv.DictReader(f))
        first = table[0]["run"] if table else ""
        kind = _study_record(path).get("study") or next(
            (k for prefix, k in CONVERGENCE_RUN_PREFIXES if first.startswith(prefix)), "time")
        heading, reference = CONVERGENCE_KINDS[kind]
        lines += [f"# {heading} study: {path.name}", "",
                  f"Each run against the last ({reference}): the largest difference over "
                  "the rings of each profile relative to the reference profile's largest value, of the "
                  "area-mean alpha_p (d_alpha_p_mean), of I and of the collision rates in the pressure window "
                  "(pp, pw) relative to the reference's, with the combined standard error on the same scale. "
                  "The paper reports differences below 3 % for the profiles and I (the paper's < 3 %). "
                  "The verdict splits the differences of 3 % or more "
                  f"into those beyond {SIGMAS:g} combined standard errors (the mesh or the time resolved) and "
                  "those within them (the noise is as large: inconclusive, a longer window would tell). A "
                  "profile is judged over all its rings, not by its largest ring difference: p_<profile> is the "
                  "chance that noise alone gives differences as large (chi-square of the rings' differences "
                  f"in their errors), and it differs when p is below {P_SIGMAS:.2%}, the chance of a normal "
                  f"error beyond {SIGMAS:g} sigma.", ""]
        header = ["run", "status", "cells", "CFD step (s)", "end (s)", "window (s)", "I_total", "d I_total", "d α_p (ring)",
                  "d α_p (area mean)", "d water U_z", "d particle U_z", "d u_RMS", "d pp /s", "d pw /s",
                  "the paper's < 3 %", "verdict"]
        lines += _table(header, [_convergence_row(line) for line in table]) + [""]
        if any(line.get("tau_w_Pa") for line in table):  # studies written before the momentum columns have none
            lines += ["## Momentum", "",
                      "Each run's momentum balance over its window (docs/models.md, Momentum coupling and the "
                      "pressure drop): the frictional gradient, (pressure force − water column − the solids' "
                      "buoyant weight)/(A L), the wall shear τ_w, the balance's residual as a fraction of the "
                      "pressure force, the in-situ solids fraction at the profile plane and the mean slip "
                      "(the area mean of water less particle U_z over the rings).", ""]
            lines += _table(["run", "frictional gradient (Pa/m)", "τ_w (Pa)", "residual / pressure force",
                             "in-situ α_p", "mean slip (m/s)"], [_momentum_row(line) for line in table]) + [""]
        lines += ["The full numbers are in convergence.csv.", ""]
        lines += _figures(path / "figures", path)
        out = path / "report.md"
    else:
        raise FileNotFoundError(f"{path} is neither a run directory (case.json) nor a study folder "
                                f"(summary.csv or convergence.csv)")
    atomic_write(out, "\n".join(lines) + "\n")
    return out
