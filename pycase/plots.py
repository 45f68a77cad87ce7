"""Figures of one run (results/figures/*.png), from the contract files and
OpenFOAM's output: radial profiles (paper Figs. 5, 9, 13 type), the pressure
drop's time series, collisions against time (Figs. 4, 8, 12 type) and where
the particles are (Figs. 3, 7, 11 type: a side
view of the pipe and the cross-section slab at the profile plane)."""
from __future__ import annotations

from pathlib import Path

import numpy as np

from .atomic import atomic_path
from .casegen import read_config
from .post.readers import PLANE_PARTICLES_FILE, in_window, read_columns, summary_of
from .validation import B_LOG, KAPPA, colebrook_friction_factor, log_law


def _pyplot():
    """matplotlib's pyplot on the Agg backend, imported when a figure is
    first drawn: it takes about a second, which `import pycase` (and every
    run-case command that draws nothing) should not pay."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def _save(fig, path: Path) -> None:
    plt = _pyplot()
    with atomic_path(path) as tmp:
        fig.savefig(tmp, dpi=110)
    plt.close(fig)


def _label(cfg) -> str:
    return (f"C_v {cfg.cv * 100:g} %, U_f {cfg.uf:g} m/s, d {cfg.dp * 1e3:g} mm, lift {cfg.lift}, "
            f"preset {cfg.preset}; averaged {cfg.timing.average_start:g}–{cfg.timing.average_end:g} s")


def profiles_figure(run_dir: Path, cfg) -> Path:
    plt = _pyplot()
    col = read_columns(run_dir / "results" / "profiles.csv")
    r = col["r_over_R"]
    fig, axes = plt.subplots(1, 3, figsize=(13, 4))
    panels = [
        (axes[0], [("alpha_p", "solids", "C3")], "solids volume fraction α_p (–)"),
        (axes[1], [("Uz_fluid_m_s", "water", "C0"), ("Uz_particle_m_s", "particles", "C1")],
         "axial velocity (m/s)"),
        (axes[2], [("u_rms_m_s", "water", "C0")], "u_RMS = √(2k/3) (m/s)"),
    ]
    for ax, series, ylabel in panels:
        for name, label, colour in series:
            ax.errorbar(r, col[name], yerr=col[f"{name}_stderr"], marker="o", ms=4, capsize=3,
                        color=colour, label=label)
        ax.set(xlabel="r/R (–)", ylabel=ylabel, xlim=(0, 1))
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    fig.suptitle(f"Radial profiles at z = {cfg.sampling.z_profile:g} m (±1 standard error): {_label(cfg)}",
                 fontsize=9)
    fig.tight_layout()
    path = run_dir / "results" / "figures" / "profiles.png"
    _save(fig, path)
    return path


def pressure_figure(run_dir: Path, cfg, pressure_series: dict) -> Path:
    plt = _pyplot()
    t, dp = pressure_series["t"], pressure_series["dp_series_Pa"]
    fig, ax = plt.subplots(figsize=(8, 3.6))
    ax.plot(t, dp / 1e3, lw=0.5, color="0.75", label="every CFD step")
    steps = max(1, int(round(0.01 / cfg.timing.dt_cfd)))
    from scipy.ndimage import uniform_filter1d  # a second to import: only when a figure needs it

    ax.plot(t, uniform_filter1d(dp, steps) / 1e3, lw=1, color="k", label=f"running mean over {steps} steps")
    if in_window(t, cfg.timing.average_start, cfg.timing.average_end).any():
        ax.axhline(pressure_series["dp_Pa"] / 1e3, color="C3", label="mean over the averaging window")
        ax.axvspan(cfg.timing.average_start, cfg.timing.average_end, color="C3", alpha=0.08)
    ax.axhline(pressure_series["water_column_Pa"] / 1e3, color="C0", ls="--", label="water column ρ g ΔL")
    ax.set(xlabel="time t (s)", ylabel="static pressure drop Δp (kPa)",
           title=f"Δp between z = {pressure_series['z_low_m']:g} and {pressure_series['z_high_m']:g} m: {_label(cfg)}")
    ax.title.set_fontsize(8)
    lo, hi = np.percentile(dp / 1e3, [2, 98])
    ax.set_ylim(min(lo, pressure_series["water_column_Pa"] / 1e3) - 0.5, hi + 0.5)
    ax.legend(fontsize=8)
    fig.tight_layout()
    path = run_dir / "results" / "figures" / "pressure_drop.png"
    _save(fig, path)
    return path


def particles_figure(run_dir: Path, cfg, cloud: dict, t: float) -> Path:
    """Side view (x-z) of every particle and the cross-section slab at the profile plane."""
    plt = _pyplot()
    pts = cloud["points"]
    radius = cfg.mesh.diameter / 2
    fig, (side, cross) = plt.subplots(1, 2, figsize=(11, 5), gridspec_kw={"width_ratios": [1, 1.3]})
    side.scatter(pts[:, 0] * 1e3, pts[:, 2], s=1, color="C1")
    side.axvline(-radius * 1e3, color="k")
    side.axvline(radius * 1e3, color="k")
    for z in (cfg.sampling.z_pressure_low, cfg.sampling.z_profile):
        side.axhline(z, color="C0", ls=":", lw=0.8)
    side.set(xlabel="x (mm)", ylabel="z (m)", title=f"all {len(pts)} particles at t = {t:g} s",
             xlim=(-radius * 1.1e3, radius * 1.1e3), ylim=(0, cfg.mesh.length))
    sel = np.abs(pts[:, 2] - cfg.sampling.z_profile) <= cfg.sampling.slab_half_width
    cross.add_patch(plt.Circle((0, 0), radius * 1e3, fill=False, color="k"))
    cross.scatter(pts[sel, 0] * 1e3, pts[sel, 1] * 1e3, s=(cfg.dp * 1e3) ** 2 * 12, color="C1", alpha=0.7)
    cross.set(xlabel="x (mm)", ylabel="y (mm)", aspect="equal",
              xlim=(-radius * 1.1e3, radius * 1.1e3), ylim=(-radius * 1.1e3, radius * 1.1e3),
              title=f"{sel.sum()} particles within ±{cfg.sampling.slab_half_width * 1e3:g} mm of z = {cfg.sampling.z_profile:g} m")
    fig.suptitle(_label(cfg), fontsize=9)
    fig.tight_layout()
    path = run_dir / "results" / "figures" / "particles.png"
    _save(fig, path)
    return path


def collisions_figure(run_dir: Path, cfg, collisions: dict) -> Path:
    """Collisions per sampling interval in the counting window against time
    (paper Figs. 4, 8, 12 type)."""
    plt = _pyplot()
    t = 0.5 * (collisions["t_start"] + collisions["t_end"])
    width = cfg.timing.write_interval
    low, high = cfg.sampling.collision_window
    fig, ax = plt.subplots(figsize=(8, 3.6))
    ax.plot(t, collisions["pp_window"], marker="o", ms=3, color="C1", label="particle–particle")
    ax.plot(t, collisions["pw_window"], marker="s", ms=3, color="C0", label="particle–wall")
    ax.axvspan(cfg.timing.average_start, cfg.timing.average_end, color="C3", alpha=0.08,
               label="averaging window")
    ax.set(xlabel="time t (s)", ylabel=f"collisions per {width:g} s (–)",
           title=f"Collisions with contact point in z = {low:g}–{high:g} m: {_label(cfg)}")
    ax.title.set_fontsize(8)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    path = run_dir / "results" / "figures" / "collisions.png"
    _save(fig, path)
    return path


def compare_runs(folder: Path, stem: str, title: str, runs: list[tuple[str, Path]],
                 parameter: tuple[str, list[float]] | None = None) -> list[Path]:
    """Cross-run figures: radial profiles of every run (paper Figs. 2, 5, 9,
    13 type), collisions against time (Figs. 4, 8, 12) and, when a parameter
    varies, I against it (Figs. 6, 10, 14).  Each figure names its runs."""
    plt = _pyplot()
    paths = []
    fig, axes = plt.subplots(1, 4, figsize=(17, 4.2))
    panels = [("alpha_p", "solids volume fraction α_p (–)"), ("Uz_fluid_m_s", "water axial velocity (m/s)"),
              ("Uz_particle_m_s", "particle axial velocity (m/s)"), ("u_rms_m_s", "u_RMS = √(2k/3) (m/s)")]
    for i, (label, run_dir) in enumerate(runs):
        col = read_columns(Path(run_dir) / "results" / "profiles.csv")
        for ax, (name, ylabel) in zip(axes, panels):
            ax.errorbar(col["r_over_R"], col[name], yerr=col[f"{name}_stderr"], marker="os^vD<>"[i % 7], ms=4,
                        capsize=3, color=f"C{i}", label=label)
            ax.set(xlabel="r/R (–)", ylabel=ylabel, xlim=(0, 1))
    for ax in axes:
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    fig.suptitle(f"Radial profiles (±1 standard error): {title}", fontsize=9)
    fig.tight_layout()
    paths.append(Path(folder) / f"{stem}-profiles.png")
    _save(fig, paths[-1])

    fig, (pp, pw) = plt.subplots(1, 2, figsize=(12, 4))
    for i, (label, run_dir) in enumerate(runs):
        path = Path(run_dir) / "results" / "collisions.csv"
        if path.exists():
            col = read_columns(path)
            if col:
                t = 0.5 * (col["t_start_s"] + col["t_end_s"])
                pp.plot(t, col["pp_window"], marker="o", ms=3, color=f"C{i}", label=label)
                pw.plot(t, col["pw_window"], marker="s", ms=3, color=f"C{i}", label=label)
    for ax, what in ((pp, "particle–particle"), (pw, "particle–wall")):
        ax.set(xlabel="time t (s)", ylabel=f"{what} collisions per interval (–)", title=what)
        ax.grid(alpha=0.3)
        if ax.get_legend_handles_labels()[0]:
            ax.legend(fontsize=7)
        else:
            ax.text(0.5, 0.5, "no collision counts in these runs", ha="center", transform=ax.transAxes)
    fig.suptitle(f"Collisions in the counting window: {title}", fontsize=9)
    fig.tight_layout()
    paths.append(Path(folder) / f"{stem}-collisions.png")
    _save(fig, paths[-1])

    if parameter is not None:
        xlabel, values = parameter
        summaries = [summary_of(d)["pressure"] for _, d in runs]
        fig, ax = plt.subplots(figsize=(6.5, 4.2))
        for key, text, colour in (("I_total", "I_total = Δp/(ρ g ΔL)", "C3"),
                                  ("I_excess", "I_excess (water column removed)", "C0")):
            y = [s[key] if s[key] is not None else np.nan for s in summaries]
            err = [s[f"{key}_stderr"] if s[f"{key}_stderr"] is not None else np.nan for s in summaries]
            ax.errorbar(values, y, yerr=err, marker="o", capsize=3, color=colour, label=text)
        ax.set(xlabel=xlabel, ylabel="hydraulic gradient I (–)", title=title)
        ax.title.set_fontsize(8)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
        fig.tight_layout()
        paths.append(Path(folder) / f"{stem}-I.png")
        _save(fig, paths[-1])
    # the runs' own directories (a time study's windows have no case.json, and share one run's particles)
    sections = [(label, Path(d)) for label, d in runs
                if (Path(d) / "results" / PLANE_PARTICLES_FILE).exists() and (Path(d) / "case.json").exists()]
    if sections:
        paths.append(cross_sections_figure(Path(folder) / f"{stem}-cross-sections.png", title, sections))
    return paths


def cross_sections_figure(path: Path, title: str, runs: list[tuple[str, Path]]) -> Path:
    """The particles in the slab round the profile plane, one pipe section a
    run (paper Figs. 3, 7, 11 type), drawn to scale and coloured by their
    axial velocity on one scale for all."""
    plt = _pyplot()
    data = []
    for label, run_dir in runs:
        col = read_columns(run_dir / "results" / PLANE_PARTICLES_FILE)
        cfg = read_config(run_dir)
        data.append((label, col, cfg.mesh.diameter / 2, cfg.sampling))
    speeds = np.concatenate([col["Uz_m_s"] for _, col, _, _ in data if col and len(col["Uz_m_s"])] or [np.zeros(1)])
    vmin, vmax = float(np.min(speeds)), float(np.max(speeds))
    n = len(data)
    columns = min(n, 4)
    rows = (n + columns - 1) // columns
    from matplotlib.collections import EllipseCollection

    fig, axes = plt.subplots(rows, columns, figsize=(3.6 * columns + 1.6, 3.6 * rows + 0.3), squeeze=False,
                             layout="constrained")
    scatter = None
    same_slab = len({(d[3].slab_half_width, d[3].z_profile) for d in data}) == 1
    for ax, (label, col, radius, sampling) in zip(axes.flat, data):
        ax.add_patch(plt.Circle((0, 0), radius * 1e3, fill=False, color="k"))
        count = len(col["x_m"]) if col else 0
        if count:
            # each bead a circle of its own diameter in the axes' millimetres
            d = col["d_m"] * 1e3
            scatter = EllipseCollection(d, d, np.zeros_like(d), units="xy",
                                        offsets=np.column_stack([col["x_m"], col["y_m"]]) * 1e3,
                                        offset_transform=ax.transData, cmap="viridis")
            scatter.set_array(col["Uz_m_s"])
            scatter.set_clim(vmin, vmax)
            ax.add_collection(scatter)
        t = f", t = {col['t_s'][0]:g} s" if count else ""
        ax.set(aspect="equal", xlim=(-1.1e3 * radius, 1.1e3 * radius), ylim=(-1.1e3 * radius, 1.1e3 * radius),
               xlabel="x (mm)", ylabel="y (mm)")
        # short enough for four sections side by side; the slab and plane
        # are the figure's title when every run has the same
        where = "" if same_slab else f" within ±{sampling.slab_half_width * 1e3:g} mm of z = {sampling.z_profile:g} m"
        ax.set_title(f"{label}\n{count} particles{where}{t}", fontsize=8)
    for ax in list(axes.flat)[n:]:
        ax.axis("off")
    if scatter is not None:
        fig.colorbar(scatter, ax=axes, shrink=0.8, label="axial velocity u_p,z (m/s)")
    slab = data[0][3]
    where = (f" within ±{slab.slab_half_width * 1e3:g} mm of the profile plane (z ≈ {slab.z_profile:g} m)"
             if same_slab else " at the profile plane")
    fig.suptitle(f"Particles{where}: {title}", fontsize=9)
    _save(fig, path)
    return path


def single_phase_figure(folder: Path, title: str, runs: list[tuple[str, dict, dict]]) -> Path:
    """Water alone: u+ against y+ of every run with the log law (left) and the
    friction factor against Re with Colebrook's smooth-pipe curve (right)."""
    plt = _pyplot()

    fig, (wall, moody) = plt.subplots(1, 2, figsize=(12, 4.5))
    y = np.logspace(0, 4, 200)
    wall.semilogx(y, log_law(y), "k--", lw=1, label=f"log law ln(y+)/{KAPPA:g} + {B_LOG:g}")
    wall.semilogx(y[y < 11], y[y < 11], "k:", lw=1, label="u+ = y+")
    for i, (label, prof, fr) in enumerate(runs):
        wall.semilogx(prof["y_plus"], prof["u_plus"], "os^vD"[i % 5], ms=3, color=f"C{i}", alpha=0.6,
                      label=f"{label} (Re_τ {fr['Re_tau']:.0f})")
        moody.errorbar(fr["Re"], fr["f"], yerr=fr["f_stderr"], marker="os^vD"[i % 5], color=f"C{i}", capsize=3,
                       label=f"{label}: {fr['error_vs_colebrook'] * 100:+.1f} %")
    wall.set(xlabel="y+ = y u_τ/ν (–)", ylabel="u+ = U_z/u_τ (–)", xlim=(1, 1e4), ylim=(0, 35),
             title="profile plane, u_τ from the measured friction")
    re = np.logspace(np.log10(3e4), np.log10(2e5), 50)
    moody.semilogx(re, [colebrook_friction_factor(r) for r in re], "k-", lw=1, label="Colebrook, smooth pipe")
    moody.set(xlabel="Re = U_f D/ν (–)", ylabel="Darcy friction factor f (–)",
              title="frictional gradient between the pressure planes")
    for ax in (wall, moody):
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize=7)
    fig.suptitle(title, fontsize=9)
    fig.tight_layout()
    path = Path(folder) / "single-phase.png"
    _save(fig, path)
    return path
