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
from .post.results import area_mean
from .studies import P_SIGMAS, SIGMAS, TABLE2_GROUPS


@dataclass
class Quantity:
    value: float
    error: float

    def minus(self, other: "Quantity") -> "Quantity":
        return Quantity(self.value - other.value, math.hypot(self.error, other.error))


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
        return " → ".join(f"{q.value:.4g} ± {q.error:.2g}{unit}" for q in values)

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
                       f"pw {pw[-1].value:.4g} ± {pw[-1].error:.2g} /s, pp {pp[-1].value:.4g} ± {pp[-1].error:.2g} /s",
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
        checks.append((what, ", ".join(f"{k}: {q.value:.4g} ± {q.error:.2g}" for k, q in ranges.items()),
                       trend(order)))
    else:
        checks.append((what, "a group has runs missing, failed or without particles at the profile plane",
                       "inconclusive"))
    return checks


def lift_checks(folder: Path) -> list[tuple[str, str, str]]:
    """docs/models.md, What the paper concludes, item 1."""
    with open(folder / "summary.csv") as f:
        # only runs with results (failed, interrupted or not started ones have none)
        lines = {line["lift"]: line for line in csv.DictReader(f) if line["status"] in ("done", "skipped")}
    if set(lines) != {"none", "saffman-magnus", "loth"}:
        return [("lift comparison", "runs missing or failed", "inconclusive")]
    prof = {lift: _profiles(folder / line["run"]) for lift, line in lines.items()}
    absent = not_at_the_plane({f"lift {lift}": _summary(folder / line["run"]) for lift, line in lines.items()})
    if absent:
        return [("lift comparison", absent, "inconclusive")]

    def centre(lift):
        return _profile_q(prof[lift], "alpha_p", 0)

    def wall(lift):
        return _profile_q(prof[lift], "alpha_p", -1)

    def ev(*pairs):
        return ", ".join(f"{label} {q.value:.4g} ± {q.error:.2g}" for label, q in pairs)

    return [
        ("Loth lift: solids fraction peaks at the centre (centre > wall ring)",
         ev(("centre", centre("loth")), ("wall", wall("loth"))), greater(centre("loth"), wall("loth"))),
        ("Loth gives a more central peak than Saffman + Magnus",
         ev(("Loth", centre("loth")), ("Saffman-Magnus", centre("saffman-magnus"))),
         greater(centre("loth"), centre("saffman-magnus"))),
        ("Without lift the centre peak is missing (centre lower than with Loth)",
         ev(("none", centre("none")), ("Loth", centre("loth"))), greater(centre("loth"), centre("none"))),
        ("Without lift the wall value is too high (higher than with Loth)",
         ev(("none", wall("none")), ("Loth", wall("loth"))), greater(wall("none"), wall("loth"))),
    ]


def modulation_checks(folder: Path) -> list[tuple[str, str, str]]:
    """What Crowe's modulation (docs/models.md, Turbulence modulation) changes in one case: each
    quantity with the modulation on against off, and whether the difference
    exceeds SIGMAS combined standard errors.  The paper's u_RMS falling with
    C_v (docs/models.md, What the paper concludes, item 2) needs the modulation to lower u_RMS."""
    with open(folder / "summary.csv") as f:
        lines = {line["turbulence_modulation"]: line for line in csv.DictReader(f)
                 if line["status"] in ("done", "skipped")}
    if set(lines) != {"on", "off"}:
        return [("modulation on against off", "runs missing or failed", "inconclusive")]
    data = {word: (_summary(folder / line["run"]), _profiles(folder / line["run"])) for word, line in lines.items()}
    absent = not_at_the_plane({f"modulation {word}": s for word, (s, _) in data.items()})
    if absent:
        return [("modulation on against off", absent, "inconclusive")]

    def compare(what, get, unit=""):
        on, off = get(*data["on"]), get(*data["off"])
        change = on.minus(off)
        verdict = {"shown": "higher with modulation", "contradicted": "lower with modulation"}.get(
            greater(on, off), "same within the noise")
        return (what, f"on {on.value:.4g} ± {on.error:.2g}{unit}, off {off.value:.4g} ± {off.error:.2g}{unit} "
                      f"({change.value / off.value * 100 if off.value else math.nan:+.1f} %)", verdict)

    return [
        compare("u_RMS (area mean)", lambda s, p: _area_mean_q(p, "u_rms_m_s"), " m/s"),
        compare("u_RMS at the centre ring", lambda s, p: _profile_q(p, "u_rms_m_s", 0), " m/s"),
        compare("u_RMS at the wall ring", lambda s, p: _profile_q(p, "u_rms_m_s", -1), " m/s"),
        compare("solids fraction at the centre ring", lambda s, p: _profile_q(p, "alpha_p", 0)),
        compare("water axial velocity at the centre ring", lambda s, p: _profile_q(p, "Uz_fluid_m_s", 0), " m/s"),
        compare("particle axial velocity (area mean)", lambda s, p: _area_mean_q(p, "Uz_particle_m_s"), " m/s"),
        compare("I_total", lambda s, p: _pressure_q(s, "I_total")),
        compare("particle-particle collisions", lambda s, p: _collision_q(s, "pp_window"), " /s"),
        compare("particle-wall collisions", lambda s, p: _collision_q(s, "pw_window"), " /s"),
    ]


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
        rows = [["static pressure drop Δp (Pa)", f"{p['dp_Pa']:.1f} ± {p['dp_Pa_stderr']:.1f}"],
                ["I_total = Δp/(ρ g ΔL)", f"{p['I_total']:.4f} ± {p['I_total_stderr']:.4f}"],
                ["I_excess (water column removed)", f"{p['I_excess']:.4f} ± {p['I_excess_stderr']:.4f}"],
                ["particles injected / in the pipe", f"{s['particles']['injected']} / {s['particles']['in_pipe']}"]]
        if c:
            rows += [["particle-particle collisions in the window (1/s)",
                      f"{c['pp_window_per_s']} ± {c['pp_window_per_s_stderr']}"],
                     ["particle-wall collisions in the window (1/s)",
                      f"{c['pw_window_per_s']} ± {c['pw_window_per_s_stderr']}"]]
        lines += _table(["quantity", "value ± standard error"], rows) + [""]
        lines += _figures(path / "results" / "figures", path)
        out = path / "results" / "report.md"
    elif (path / "summary.csv").exists():
        with open(path / "summary.csv") as f:
            table = list(csv.DictReader(f))
        if any(line["row"] for line in table):
            title, checks, heading = "Table 2 matrix", table2_checks(path), "The paper's conclusions (docs/models.md, What the paper concludes)"
            columns = ["conclusion", "these results", "verdict"]
        elif all(line["run"].startswith("modulation-") for line in table):
            title, checks, heading = ("Turbulence modulation study", modulation_checks(path),
                                      "What the modulation changes (on against off)")
            columns = ["quantity", "these results", "difference"]
        else:
            title, checks, heading = "Lift study", lift_checks(path), "The paper's conclusions (docs/models.md, What the paper concludes)"
            columns = ["conclusion", "these results", "verdict"]
        lines += [f"# {title}: {path.name}", "",
                  f"SIGMAS = {SIGMAS:g}: a step of a trend counts when it exceeds {SIGMAS:g} combined standard "
                  "errors (batch means).", ""]
        keys = ["row", "run", "status", "cv", "uf_m_s", "dp_mm", "lift", "turbulence_modulation", "I_total",
                "I_total_stderr", "I_excess", "pp_window_per_s", "pw_window_per_s"]
        lines += _table(keys, [[line.get(k, "") for k in keys] for line in table]) + [""]
        lines += [f"## {heading}", ""]
        lines += _table(columns, [list(c) for c in checks]) + [""]
        lines += _figures(path / "figures", path)
        out = path / "report.md"
    elif (path / "convergence.csv").exists():
        with open(path / "convergence.csv") as f:
            table = list(csv.DictReader(f))
        first = table[0]["run"] if table else ""
        kind = "Mesh" if first.startswith("mesh") else "Coupling-interval" if first.startswith("dt-") else "Simulated-time"
        lines += [f"# {kind} study: {path.name}", "",
                  "Each run against the last (the finest mesh / the longest time / the paper's CFD step): the largest difference over "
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
        lines += ["The full numbers are in convergence.csv.", ""]
        lines += _figures(path / "figures", path)
        out = path / "report.md"
    else:
        raise FileNotFoundError(f"{path} is neither a run directory (case.json) nor a study folder "
                                f"(summary.csv or convergence.csv)")
    atomic_write(out, "\n".join(lines) + "\n")
    return out
