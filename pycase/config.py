"""The single source of every input of a run: `CaseConfig`.

Everything is SI inside (`case.json` too); the CLI takes the paper's Table 2
units (C_v in %, U_f in m/s, d in mm) and converts once, here.  A config is
validated as a whole before anything is written or run: `validate()` raises a
`ConfigError` naming the field, the value, the reason and what is allowed.
"""
from __future__ import annotations

import dataclasses
import json
import math
from dataclasses import dataclass, field, fields

from . import dem
from .mesh import insertion_radius

WATER_DENSITY = 998.2  # kg/m^3 (docs/models.md, The case)
WATER_VISCOSITY = 1.0e-3  # Pa s
# Impact Stokes number below which a sphere does not rebound from a wall in a
# liquid (Joseph et al. 2001; CaseConfig.impact_speed)
REBOUND_STOKES = 10.0


class ConfigError(ValueError):
    """A bad input: which field, which value, why, and what is allowed."""

    def __init__(self, field_name: str, value, reason: str, allowed: str):
        self.field_name, self.value, self.reason, self.allowed = field_name, value, reason, allowed
        super().__init__(f"{field_name} = {value!r}: {reason}; allowed: {allowed}")


class _SIValue(float):
    """An SI value that prints with the CLI's unit too: 0.04 (= 40 mm)."""

    def __new__(cls, si: float, shown: float, unit: str):
        obj = super().__new__(cls, si)
        obj.text = f"{si:g} (= {shown:g} {unit})"
        return obj

    def __repr__(self) -> str:
        return self.text


@dataclass
class Material:
    """Particle and wall material (paper Table 1)."""

    rho_p: float = 2450.0  # kg/m^3
    youngs_modulus: float = 1.0e7  # Pa
    poissons_ratio: float = 0.3
    restitution_pp: float = 0.85
    restitution_pw: float = 0.85
    friction_pp: float = 0.1
    friction_pw: float = 0.2
    rolling_friction_pp: float = 0.0  # off, as in the paper
    rolling_friction_pw: float = 0.0
    wall_youngs_modulus: float | None = None  # Pa; None: the particle's
    wall_poissons_ratio: float | None = None  # None: the particle's

    @property
    def wall_e(self) -> float:
        return self.youngs_modulus if self.wall_youngs_modulus is None else self.wall_youngs_modulus

    @property
    def wall_nu(self) -> float:
        return self.poissons_ratio if self.wall_poissons_ratio is None else self.wall_poissons_ratio


@dataclass
class Mesh:
    """O-grid pipe mesh (see pycase.mesh)."""

    diameter: float = 0.0304  # m
    length: float = 2.5  # m
    n_core: int = 8  # cells across the core square
    n_radial: int = 12  # cells from the core square to the wall
    n_axial: int = 200
    wall_cell: float = 0.26e-3  # m, first wall-cell thickness
    core_fraction: float = 0.44  # core square half-width / R


@dataclass
class Timing:
    dt_cfd: float = 2.0e-4  # s
    dt_dem: float = 2.0e-5  # s; dt_cfd is a whole multiple of it
    end_time: float = 4.0  # s
    write_interval: float = 0.05  # s: fields and sampling
    average_start: float = 2.0  # s
    average_end: float = 4.0  # s
    # Field times kept on disk (OpenFOAM's purgeWrite: older ones are deleted
    # as new ones are written); 0 keeps every one.  Post-processing needs only
    # the function-object output and the last time; restarts need the last.
    keep_times: int = 4


@dataclass
class Sampling:
    z_profile: float = 2.2  # m
    z_pressure_low: float = 1.7  # m
    z_pressure_high: float = 2.2  # m
    n_bins: int = 10  # equal-area radial bins
    slab_half_width: float = 0.01  # m, particles within z_profile +- this
    # Collisions are counted with their contact point in this z window;
    # None: between the pressure planes (the paper's 1.7-2.2 m)
    collision_z_min: float | None = None  # m
    collision_z_max: float | None = None  # m

    @property
    def collision_window(self) -> tuple[float, float]:
        low = self.z_pressure_low if self.collision_z_min is None else self.collision_z_min
        high = self.z_pressure_high if self.collision_z_max is None else self.collision_z_max
        return low, high


@dataclass
class CaseConfig:
    cv: float = 0.025  # inlet solids volume fraction
    uf: float = 4.5  # m/s
    dp: float = 2.0e-3  # m
    lift: str = "loth"  # lift set: see LIFT_MODELS
    pressure_gradient: str = "full"  # pressure-gradient force: see PRESSURE_GRADIENT_FORCES
    volume_spread: str = "axial-spline"  # how a particle's volume reaches the cells: see VOLUME_SPREADS
    # Readings the paper leaves open (docs/models.md, Readings of the lift, and
    # Turbulence modulation): see SLIP_READINGS and LOTH_SPIN_READINGS
    lift_slip: str = "instantaneous"  # the slip the lift models see
    loth_spin: str = "absolute"  # the spin of Loth's spin part
    modulation_slip: str = "instantaneous"  # the slip of Crowe's Re_p and |u - v|^2
    dem_loop: str = "openfoam"  # how the DEM sub-steps run: see DEM_LOOPS
    preset: str = "quick"
    table2_row: int | None = None
    n_procs: int = 1
    seed: int = 1  # random draws (injection positions, random walk)
    turbulence_modulation: bool = True  # Crowe's S_k, S_eps (docs/models.md, Turbulence modulation)
    wall_function: str = "standard"  # k-epsilon wall treatment: see WALL_FUNCTIONS
    material: Material = field(default_factory=Material)
    mesh: Mesh = field(default_factory=Mesh)
    timing: Timing = field(default_factory=Timing)
    sampling: Sampling = field(default_factory=Sampling)
    rho_f: float = WATER_DENSITY
    mu_f: float = WATER_VISCOSITY

    # ---- derived quantities (one place for each formula) ----
    @property
    def pipe_area(self) -> float:
        return math.pi * self.mesh.diameter**2 / 4.0

    @property
    def particle_volume(self) -> float:
        return math.pi * self.dp**3 / 6.0

    @property
    def injection_rate(self) -> float:
        """Particles per second, N = C_v U_f A / V_p (docs/models.md, The case)."""
        return self.cv * self.uf * self.pipe_area / self.particle_volume

    @property
    def nu_f(self) -> float:
        return self.mu_f / self.rho_f

    @property
    def impact_speed(self) -> float:
        """The normal speed above which a contact start counts as an impact
        (docs/models.md, Contacts): that of the impact Stokes number
        St = rho_p v d/(9 mu) = REBOUND_STOKES, below which a sphere striking
        a wall in a liquid does not rebound (Joseph, Zenit, Hunt &
        Rosenwinkel 2001, J. Fluid Mech. 433: rebound begins near St 10)."""
        return 9.0 * REBOUND_STOKES * self.mu_f / (self.material.rho_p * self.dp)

    @property
    def insertion_area_fraction(self) -> float:
        """Area of the disc of injected centres over the pipe section."""
        return math.pi * insertion_radius(self) ** 2 / self.pipe_area

    @property
    def inlet_packing(self) -> float:
        """Solids fraction of the layer the injection fills: the whole flux
        C_v U_f A enters through the injection disc."""
        return self.cv / self.insertion_area_fraction

    def time_step_check(self) -> dem.TimeStepCheck:
        """The DEM step against the Rayleigh step and the Hertz contact time at
        the conveying velocity (pycase.dem)."""
        mat = self.material
        return dem.check_time_step(self.timing.dt_dem, self.dp, mat.rho_p, mat.youngs_modulus,
                                   mat.poissons_ratio, mat.wall_e, mat.wall_nu, impact_speed=self.uf)

    def warnings(self) -> list[str]:
        """What is allowed but doubtful (shown before a run starts)."""
        if self.cv <= 0:
            return []
        out = self.time_step_check().problems(soft=True)
        if self.inlet_packing > INLET_PACKING_SOFT:
            out.append(f"particles fill {self.inlet_packing:.0%} of the layer they are injected into (above "
                       f"{INLET_PACKING_SOFT:.0%}): injection may have to wait for free places (logged as 'no free place')")
        return out

    def to_dict(self) -> dict:
        return dataclasses.asdict(self)

    def to_json(self) -> str:
        return json.dumps(self.to_dict(), indent=2, sort_keys=True)

    @classmethod
    def from_dict(cls, data: dict) -> "CaseConfig":
        data = dict(data)
        groups = {"material": Material, "mesh": Mesh, "timing": Timing, "sampling": Sampling}
        kwargs = {}
        known = {f.name for f in fields(cls)}
        for key, value in data.items():
            if key not in known:
                raise ConfigError(key, value, "unknown key", ", ".join(sorted(known)))
            if key in groups:
                if not isinstance(value, dict):
                    raise ConfigError(key, value, "must be a table of fields",
                                      ", ".join(sorted(f.name for f in fields(groups[key]))))
                sub_known = {f.name for f in fields(groups[key])}
                for sub in value:
                    if sub not in sub_known:
                        raise ConfigError(f"{key}.{sub}", value[sub], "unknown key", ", ".join(sorted(sub_known)))
                kwargs[key] = groups[key](**value)
            else:
                kwargs[key] = value
        return cls(**kwargs)

    # ---- validation ----
    def validate(self) -> "CaseConfig":
        def need(ok: bool, name: str, value, reason: str, allowed: str):
            if not ok:
                raise ConfigError(name, value, reason, allowed)

        def positive(name: str, value):
            need(isinstance(value, (int, float)) and math.isfinite(value) and value > 0,
                 name, value, "must be a positive number", "> 0")

        _check_types(self)
        need(self.preset in PRESETS, "preset", self.preset, "unknown preset", ", ".join(PRESETS))
        need(self.lift in LIFT_MODELS, "lift", self.lift, "unknown lift set", ", ".join(LIFT_MODELS))
        need(self.pressure_gradient in PRESSURE_GRADIENT_FORCES, "pressure_gradient", self.pressure_gradient,
             "unknown pressure-gradient force", ", ".join(PRESSURE_GRADIENT_FORCES))
        need(self.volume_spread in VOLUME_SPREADS, "volume_spread", self.volume_spread,
             "unknown volume spread", ", ".join(VOLUME_SPREADS))
        need(self.dem_loop in DEM_LOOPS, "dem_loop", self.dem_loop, "unknown DEM loop", ", ".join(DEM_LOOPS))
        need(self.dem_loop != "flat" or self.n_procs == 1, "n_procs", self.n_procs,
             "the flat DEM loop runs on one process for now", "1 with dem_loop flat, or dem_loop openfoam")
        for name, known in (("lift_slip", SLIP_READINGS), ("loth_spin", LOTH_SPIN_READINGS),
                            ("modulation_slip", SLIP_READINGS)):
            need(getattr(self, name) in known, name, getattr(self, name), "unknown reading", ", ".join(known))
        if self.table2_row is not None:
            need(self.table2_row in TABLE2, "table2_row", self.table2_row, "no such Table 2 row", "1-9")
        need(isinstance(self.cv, (int, float)) and math.isfinite(self.cv) and 0 <= self.cv < 0.60,
             "cv", _SIValue(self.cv, self.cv * 100, "%"), "solids volume fraction out of range", "0 <= C_v < 60 %")
        positive("uf", self.uf)
        need(isinstance(self.dp, (int, float)) and math.isfinite(self.dp) and self.dp > 0,
             "dp", _SIValue(self.dp, self.dp * 1e3, "mm"), "must be a positive number", "> 0 mm")
        need(isinstance(self.n_procs, int) and 1 <= self.n_procs <= 64, "n_procs", self.n_procs,
             "number of MPI processes out of range", "integer 1-64")
        m = self.mesh
        for name in ("diameter", "length", "wall_cell"):
            positive(f"mesh.{name}", getattr(m, name))
        for name in ("n_core", "n_radial", "n_axial"):
            value = getattr(m, name)
            need(isinstance(value, int) and value >= 2, f"mesh.{name}", value,
                 "cell count must be an integer of at least 2", "integer >= 2")
        need(0.2 <= m.core_fraction <= 0.6, "mesh.core_fraction", m.core_fraction,
             "core square half-width out of range", "0.2-0.6 of R")
        outer = (1 - m.core_fraction) * m.diameter / 2
        need(m.wall_cell * m.n_radial < outer, "mesh.wall_cell", m.wall_cell,
             f"{m.n_radial} wall cells of this thickness do not fit in the {outer * 1e3:.2f} mm outer ring",
             f"< {outer / m.n_radial * 1e3:.3f} mm")
        need(self.dp < m.diameter, "dp", _SIValue(self.dp, self.dp * 1e3, "mm"), "particle is wider than the pipe",
             f"< {m.diameter * 1e3:g} mm (pipe diameter)")
        for name in ("rho_p", "youngs_modulus"):
            positive(f"material.{name}", getattr(self.material, name))
        need(0 <= self.material.poissons_ratio < 0.5, "material.poissons_ratio", self.material.poissons_ratio,
             "Poisson's ratio out of range", "0 <= nu < 0.5")
        for name in ("restitution_pp", "restitution_pw"):
            value = getattr(self.material, name)
            need(isinstance(value, (int, float)) and 0 < value <= 1, f"material.{name}", value,
                 "restitution coefficient out of range", "0 < e <= 1")
        for name in ("friction_pp", "friction_pw", "rolling_friction_pp", "rolling_friction_pw"):
            value = getattr(self.material, name)
            need(isinstance(value, (int, float)) and math.isfinite(value) and value >= 0, f"material.{name}",
                 value, "friction coefficient must be a number >= 0", ">= 0")
        if self.material.wall_youngs_modulus is not None:
            positive("material.wall_youngs_modulus", self.material.wall_youngs_modulus)
        if self.material.wall_poissons_ratio is not None:
            need(0 <= self.material.wall_poissons_ratio < 0.5, "material.wall_poissons_ratio",
                 self.material.wall_poissons_ratio, "Poisson's ratio out of range", "0 <= nu < 0.5")
        need(self.wall_function in WALL_FUNCTIONS, "wall_function", self.wall_function,
             "unknown wall treatment", ", ".join(WALL_FUNCTIONS))
        need(isinstance(self.turbulence_modulation, bool), "turbulence_modulation", self.turbulence_modulation,
             "must be a switch", "true (on) or false (off)")
        need(isinstance(self.seed, int) and 0 <= self.seed < 2**31, "seed", self.seed,
             "random seed must be a non-negative integer", "integer 0 - 2^31-1")
        positive("rho_f", self.rho_f)
        positive("mu_f", self.mu_f)
        t = self.timing
        for name in ("dt_cfd", "end_time", "write_interval"):
            positive(f"timing.{name}", getattr(t, name))
        need(t.dt_cfd < t.end_time, "timing.dt_cfd", t.dt_cfd, "CFD step longer than the run", f"< end time {t.end_time} s")
        positive("timing.dt_dem", t.dt_dem)
        need(t.dt_dem <= t.dt_cfd, "timing.dt_dem", t.dt_dem, "DEM step longer than the CFD step",
             f"<= dt_cfd ({t.dt_cfd} s)")
        sub_steps = t.dt_cfd / t.dt_dem
        need(abs(sub_steps - round(sub_steps)) < 1e-6 * sub_steps, "timing.dt_dem", t.dt_dem,
             "the CFD step must be a whole multiple of the DEM step", f"dt_cfd / k, e.g. {t.dt_cfd / 10:g} s")
        need(isinstance(t.keep_times, int) and t.keep_times >= 0, "timing.keep_times", t.keep_times,
             "number of field times to keep", "integer >= 0 (0 keeps all)")
        steps = t.write_interval / t.dt_cfd
        need(abs(steps - round(steps)) < 1e-6 * steps, "timing.write_interval", t.write_interval,
             "must be a whole multiple of the CFD step", f"k x {t.dt_cfd} s")
        writes = t.end_time / t.write_interval
        need(abs(writes - round(writes)) < 1e-6 * writes, "timing.end_time", t.end_time,
             "the end time must be a write time (a whole number of write intervals: its fields are written)",
             f"k x {t.write_interval} s")
        need(0 <= t.average_start < t.average_end <= t.end_time + 1e-12, "timing.average_start",
             (t.average_start, t.average_end), "averaging window outside the simulated time",
             f"0 <= start < end <= end time ({t.end_time} s)")
        last_write = math.floor(t.average_end / t.write_interval + 1e-9) * t.write_interval
        need(last_write >= max(t.average_start, t.write_interval) - 1e-12, "timing.average_end", t.average_end,
             "the averaging window holds no written time (fields are sampled every write interval)",
             f"a window containing a multiple of {t.write_interval} s")
        s = self.sampling
        for name in ("z_profile", "z_pressure_low", "z_pressure_high"):
            value = getattr(s, name)
            need(0 < value < m.length, f"sampling.{name}", value, "sampling plane outside the pipe",
                 f"0 < z < pipe length {m.length} m")
        need(s.z_pressure_low < s.z_pressure_high, "sampling.z_pressure_low", s.z_pressure_low,
             "pressure planes in the wrong order", f"< z_pressure_high ({s.z_pressure_high} m)")
        need(isinstance(s.n_bins, int) and 1 <= s.n_bins <= 100, "sampling.n_bins", s.n_bins,
             "radial bin count out of range", "integer 1-100")
        positive("sampling.slab_half_width", s.slab_half_width)
        low, high = s.collision_window
        for name, value in (("sampling.collision_z_min", low), ("sampling.collision_z_max", high)):
            need(isinstance(value, (int, float)) and 0 <= value <= m.length, name, value,
                 "collision window outside the pipe", f"0 <= z <= pipe length {m.length} m")
        need(low < high, "sampling.collision_z_min", low, "collision window empty or reversed",
             f"< collision_z_max ({high} m)")
        if self.cv > 0:
            packing = self.inlet_packing
            need(packing <= INLET_PACKING_HARD, "cv", _SIValue(self.cv, self.cv * 100, "%"),
                 f"the inlet cannot place this solids flux without overlaps: particles would fill "
                 f"{packing:.0%} of the volume they enter in (injection disc of {self.insertion_area_fraction:.0%} "
                 f"of the section), beyond random packing's jamming limit {INLET_PACKING_HARD:.1%}",
                 f"C_v <= {INLET_PACKING_HARD * self.insertion_area_fraction * 100:.1f} %"
                 f" for d = {self.dp * 1e3:g} mm in this pipe")
            hard = self.time_step_check().problems(soft=False)
            need(not hard, "timing.dt_dem", t.dt_dem, "; ".join(hard) + " (the contacts would not be resolved)",
                 f"<= {dem.RAYLEIGH_HARD:.0%} of the Rayleigh step and >= {dem.STEPS_HARD:g} steps per contact "
                 f"(recommended: <= {dem.RAYLEIGH_SOFT:.0%} and >= {dem.STEPS_SOFT:g})")
        return self


# Random sequential addition of equal spheres jams at a volume fraction of
# 0.384 (Torquato, Uche & Stillinger 2006): the injection cannot place more.
# Measured with pipeInletInjection: 34.5 % (C_v 30 % at 1.5 m/s, d 2 mm)
# was placed exactly without a wait, hence the warning only above 35 %.
INLET_PACKING_HARD = 0.384
INLET_PACKING_SOFT = 0.35

# k-epsilon wall treatments -> (nut wall function, epsilonWallFunction's
# lowReCorrection).  "standard": the log law, laminar below y+ = 11.53;
# "spalding": Spalding's single law of the wall, valid at any y+ of the first cell.
WALL_FUNCTIONS = {"standard": ("nutkWallFunction", False), "spalding": ("nutUSpaldingWallFunction", True)}

# Lift sets (cases/verticalPipe/constant/liftModels/<name>)
LIFT_MODELS = ("loth", "saffman-magnus", "none")

# Which slip a model sees (docs/models.md, Readings of the lift): "instantaneous",
# the carrier velocity with the random walk's u' (the paper's text after Eq. 24:
# the instantaneous velocity in all the models); "mean", u' removed (Eq. 9
# writes Crowe's Re_p with the mean fluid velocity).
SLIP_READINGS = ("instantaneous", "mean")
# The spin of Loth's spin lift: "absolute", the particle's own spin Omega_p (the
# paper's Eq. 12); "relative", Omega_p - omega_f/2; "equilibrium", omega_f/2
# (a torque-free sphere in shear at low Re), whatever the DEM spin.
LOTH_SPIN_READINGS = ("absolute", "relative", "equilibrium")

# Pressure-gradient forces (cases/verticalPipe/constant/pressureGradientForces/<name>).
# "full": the paper's F_p = -V_p grad p (Eq. 20), the water taking -alpha_f grad p;
# "carrier-acceleration": OpenFOAM's rho_f V DU_f/Dt, the water taking all of -grad p
# (DPMFoam's form, every run before the option existed).
PRESSURE_GRADIENT_FORCES = ("full", "carrier-acceleration")

# How a particle's volume (and its sources) reach the cells -> the cloud's
# volumeSpread method.  "divided": the paper's 64 parts, each in the cell
# holding it; "axial-spline": the same parts, each shared with the cell's two
# axial neighbours by the quadratic B-spline of its axial position, so that
# the solids below a cross-section change smoothly as particles move (docs/models.md,
# The fluid fraction).
VOLUME_SPREADS = {"axial-spline": "axialSpline", "divided": "divided"}

# How the DEM sub-steps of a CFD step run (docs/models.md, The DEM loop):
# "openfoam", OpenFOAM's leapfrog, three passes through the mesh per sub-step,
# the faceted mesh wall; "flat", the same leapfrog over flat arrays with the
# mesh tracked once per CFD step and the exact cylinder as the wall (serial).
DEM_LOOPS = ("openfoam", "flat")

# Paper Table 2: row -> (C_v, U_f m/s, d m).  Rows 2, 6 and 9 are the same case.
TABLE2 = {
    1: (0.010, 4.5, 2.0e-3),
    2: (0.025, 4.5, 2.0e-3),
    3: (0.050, 4.5, 2.0e-3),
    4: (0.025, 1.5, 2.0e-3),
    5: (0.025, 3.0, 2.0e-3),
    6: (0.025, 4.5, 2.0e-3),
    7: (0.025, 4.5, 1.0e-3),
    8: (0.025, 4.5, 1.5e-3),
    9: (0.025, 4.5, 2.0e-3),
}

# Presets: what each trades against `paper` is in docs/getting-started.md.
PRESETS = {
    # A short pipe and coarse mesh, a few hundred particles, for tests and CI.
    "smoke": dict(
        cv=0.005, n_procs=1,
        mesh=dict(length=0.6, n_core=8, n_radial=6, n_axial=60),
        timing=dict(end_time=0.2, average_start=0.1, average_end=0.2, keep_times=0),
        sampling=dict(z_profile=0.5, z_pressure_low=0.3, z_pressure_high=0.5, n_bins=5),
    ),
    # The real pipe and physics on a coarse mesh, short simulated time;
    # Table 2 row 1's loading (C_v 1 %) unless told otherwise, to fit in minutes.
    "quick": dict(
        cv=0.010, n_procs=2,
        mesh=dict(length=2.5, n_core=8, n_radial=6, n_axial=125),
        timing=dict(end_time=0.6, average_start=0.5, average_end=0.6),
        sampling=dict(n_bins=8),
    ),
    # The paper's mesh (89,600 cells), steps, 4 s with 2-4 s averaging.
    "paper": dict(
        n_procs=2,
        mesh=dict(length=2.5, n_core=8, n_radial=12, n_axial=200),
        timing=dict(end_time=4.0, average_start=2.0, average_end=4.0),
    ),
}


def _merge(base: dict, over: dict) -> dict:
    out = dict(base)
    for key, value in over.items():
        out[key] = _merge(out.get(key, {}), value) if isinstance(value, dict) else value
    return out


def make_config(preset: str = "quick", *, table2_row: int | None = None, cv: float | None = None,
                uf: float | None = None, dp: float | None = None, end_time: float | None = None,
                lift: str | None = None, n_procs: int | None = None, dt_dem: float | None = None,
                dt_cfd: float | None = None, window: float | None = None,
                seed: int | None = None, turbulence_modulation: bool | None = None,
                wall_function: str | None = None, pressure_gradient: str | None = None,
                volume_spread: str | None = None, lift_slip: str | None = None, loth_spin: str | None = None,
                modulation_slip: str | None = None, dem_loop: str | None = None) -> CaseConfig:
    """A validated config from a preset, optionally a Table 2 row, and overrides (SI)."""
    if preset not in PRESETS:
        raise ConfigError("preset", preset, "unknown preset", ", ".join(PRESETS))
    data = _merge({"preset": preset}, PRESETS[preset])
    if n_procs is not None:
        data["n_procs"] = n_procs
    elif dem_loop == "flat":
        data["n_procs"] = 1  # the flat DEM loop runs on one process (for now), whatever the preset's
    if seed is not None:
        data["seed"] = seed
    if turbulence_modulation is not None:
        data["turbulence_modulation"] = turbulence_modulation
    if wall_function is not None:
        data["wall_function"] = wall_function
    if dt_dem is not None:
        data.setdefault("timing", {})["dt_dem"] = dt_dem
    if dt_cfd is not None:
        data.setdefault("timing", {})["dt_cfd"] = dt_cfd
    if table2_row is not None:
        if table2_row not in TABLE2:
            raise ConfigError("case", table2_row, "no such Table 2 row", "1-9")
        data["cv"], data["uf"], data["dp"] = TABLE2[table2_row]
        data["table2_row"] = table2_row
    for name, value in (("cv", cv), ("uf", uf), ("dp", dp), ("lift", lift), ("pressure_gradient", pressure_gradient),
                        ("volume_spread", volume_spread), ("lift_slip", lift_slip), ("loth_spin", loth_spin),
                        ("modulation_slip", modulation_slip), ("dem_loop", dem_loop)):
        if value is not None:
            data[name] = value
    if end_time is not None or window is not None:
        _set_timing(data.setdefault("timing", {}), end_time, window)
    return CaseConfig.from_dict(data).validate()


def _set_timing(timing: dict, end_time: float | None, window: float | None) -> None:
    """Set a timing dict's end time and averaging window in place: the window
    ends at the end time; its length is kept unless given (cut at t = 0 for a
    run shorter than the window)."""
    base = _merge(dataclasses.asdict(Timing()), timing)
    for name, value in (("end_time", end_time), ("window", window)):
        if value is not None and not (isinstance(value, (int, float)) and not isinstance(value, bool)
                                      and math.isfinite(value) and value > 0):
            raise ConfigError(name, value, "must be a positive number", "> 0 s")
    end = base["end_time"] if end_time is None else end_time
    length = base["average_end"] - base["average_start"] if window is None else window
    if window is not None and window > end:
        raise ConfigError("window", length, f"the averaging window is longer than the run ({end:g} s)",
                          f"<= end time {end:g} s")
    timing["end_time"] = end
    timing["average_end"] = end
    timing["average_start"] = max(0.0, end - length)


def retimed(cfg: CaseConfig, end_time: float | None = None, window: float | None = None) -> CaseConfig:
    """cfg with another end time and/or averaging window length (the window
    ends at the end time), validated: a run continued past its end time."""
    data = cfg.to_dict()
    _set_timing(data["timing"], end_time, window)
    return CaseConfig.from_dict(data).validate()


_TYPES = {"float": ((int, float), "a number"), "int": ((int,), "an integer"), "bool": ((bool,), "true or false"),
          "str": ((str,), "a string")}


def _check_types(obj, prefix: str = "") -> None:
    """Every field holds its declared type (from a config file anything can
    come): the error names the field.  Booleans are not numbers here."""
    for f in fields(obj):
        value = getattr(obj, f.name)
        name = f"{prefix}{f.name}"
        if dataclasses.is_dataclass(value):
            _check_types(value, f"{name}.")
            continue
        declared = [t.strip() for t in str(f.type).split("|")]
        if value is None and "None" in declared:
            continue
        base = next(t for t in declared if t != "None")
        if base not in _TYPES:
            continue
        types, text = _TYPES[base]
        if not isinstance(value, types) or (base != "bool" and isinstance(value, bool)):
            raise ConfigError(name, value, f"must be {text}", text + (" or unset" if "None" in declared else ""))


def load_config_file(path) -> "CaseConfig":
    """A case from a TOML file with case.json's schema (SI units): the file's
    `preset` (default quick) gives every value the file does not set; unknown
    keys are errors."""
    import tomllib
    from pathlib import Path

    path = Path(path)
    try:
        data = tomllib.loads(path.read_text())
    except FileNotFoundError:
        raise ConfigError("config", str(path), "no such file", "a TOML file with case.json's fields") from None
    except tomllib.TOMLDecodeError as e:
        raise ConfigError("config", str(path), f"not valid TOML ({e})", "TOML, e.g. cv = 0.025") from None
    preset = data.get("preset", "quick")
    if preset not in PRESETS:
        raise ConfigError("preset", preset, "unknown preset", ", ".join(PRESETS))
    base = CaseConfig.from_dict(_merge({"preset": preset}, PRESETS[preset])).to_dict()
    CaseConfig.from_dict(data)  # unknown keys and malformed tables, named as in the file
    return CaseConfig.from_dict(_merge(base, data)).validate()
