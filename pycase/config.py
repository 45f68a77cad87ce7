"""The single source of every input of a run: `CaseConfig`.

Everything is SI inside (`case.json` too); the CLI takes the paper's Table 2
units (C_v in %, U_f in m/s, d in mm) and converts once, here (`case_in_si`).  The schema is
pydantic's: every field declares its type, its range and, for the error
message, why a value outside it is refused and what is allowed; unknown keys
are refused; the rules that tie fields together (step multiples, the window,
the sampling planes, the inlet packing, the Rayleigh step) are one validator,
`CaseConfig._rules_across_fields`.  A config is validated as a whole when it
is made (`from_dict`, `make_config`, `load_config_file`) and again by
`validate()` after fields were set one by one; either raises a `ConfigError`
naming the field, the value, the reason and what is allowed.  The JSON
schema (`CaseConfig.model_json_schema()`) is the config file's reference in
the docs (docs/cli.md).
"""
from __future__ import annotations

import json
import math
import tomllib
import typing
from pathlib import Path
from typing import Literal

from pydantic import BaseModel, ConfigDict, Field, ValidationError, model_validator

from . import dem
from .formulas import sphere_volume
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
# "flat" (the default), the leapfrog over flat arrays with the mesh tracked
# once per CFD step and the round pipe (or the facets, flat_wall) as the
# wall; "openfoam", OpenFOAM's leapfrog, three passes through the mesh per
# sub-step, the faceted mesh wall.
DEM_LOOPS = ("openfoam", "flat")
# The flat DEM loop's wall: the exact round pipe, or the mesh's facets (the openfoam loop's)
FLAT_WALLS = ("cylinder", "mesh")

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
    # Table 2 row 1's loading (C_v 1 %) unless told otherwise, to fit in
    # minutes.  A CFD step of 5e-4 s (25 DEM steps): the coupling-interval
    # study on this mesh (row 1, 3 s, docs/results/coupling-study-quick-1)
    # found it within the noise of the paper's 2e-4 s, and 1e-3 s not.
    "quick": dict(
        cv=0.010, n_procs=2,
        mesh=dict(length=2.5, n_core=8, n_radial=6, n_axial=125),
        timing=dict(end_time=0.6, average_start=0.5, average_end=0.6, dt_cfd=5e-4),
        sampling=dict(n_bins=8),
    ),
    # The paper's mesh (89,600 cells), steps, 4 s with 2-4 s averaging.
    "paper": dict(
        n_procs=2,
        mesh=dict(length=2.5, n_core=8, n_radial=12, n_axial=200),
        timing=dict(end_time=4.0, average_start=2.0, average_end=4.0),
    ),
}


def _field(default=None, doc: str = "", reason: str = "", allowed: str = "", shown_in: tuple | None = None,
           **limits):
    """A schema field: its default, its meaning (the docs' table), its range
    as pydantic limits (gt, ge, lt, le) and, for a value outside the range,
    the reason and the allowed values of the error message.  `shown_in`
    (unit, factor): the value is shown in the CLI's unit as well."""
    extra = {key: value for key, value in (("reason", reason), ("allowed", allowed), ("shown_in", shown_in)) if value}
    return Field(default, description=doc, json_schema_extra=extra or None, **limits)


def _positive(default, doc: str, unit: str = "", **kwargs):
    return _field(default, doc, "must be a positive number", f"> 0{' ' + unit if unit else ''}", gt=0, **kwargs)


class _Schema(BaseModel):
    """Strict types (an integer is a number; a boolean is not), finite
    numbers, no unknown keys."""

    model_config = ConfigDict(extra="forbid", strict=True, allow_inf_nan=False)


class Material(_Schema):
    """Particle and wall material (paper Table 1)."""

    rho_p: float = _positive(2450.0, "particle density, kg/m^3")
    youngs_modulus: float = _positive(1.0e7, "particle Young's modulus, Pa")
    poissons_ratio: float = _field(0.3, "particle Poisson's ratio", "Poisson's ratio out of range", "0 <= nu < 0.5",
                                   ge=0, lt=0.5)
    restitution_pp: float = _field(0.85, "restitution coefficient, particle-particle",
                                   "restitution coefficient out of range", "0 < e <= 1", gt=0, le=1)
    restitution_pw: float = _field(0.85, "restitution coefficient, particle-wall",
                                   "restitution coefficient out of range", "0 < e <= 1", gt=0, le=1)
    friction_pp: float = _field(0.1, "sliding friction coefficient, particle-particle",
                                "friction coefficient must be a number >= 0", ">= 0", ge=0)
    friction_pw: float = _field(0.2, "sliding friction coefficient, particle-wall",
                                "friction coefficient must be a number >= 0", ">= 0", ge=0)
    rolling_friction_pp: float = _field(0.0, "rolling friction coefficient, particle-particle (0: off, as in the paper)",
                                        "friction coefficient must be a number >= 0", ">= 0", ge=0)
    rolling_friction_pw: float = _field(0.0, "rolling friction coefficient, particle-wall (0: off)",
                                        "friction coefficient must be a number >= 0", ">= 0", ge=0)
    wall_youngs_modulus: float | None = _positive(None, "wall Young's modulus, Pa (unset: the particle's)")
    wall_poissons_ratio: float | None = _field(None, "wall Poisson's ratio (unset: the particle's)",
                                               "Poisson's ratio out of range", "0 <= nu < 0.5", ge=0, lt=0.5)

    @property
    def wall_e(self) -> float:
        return self.youngs_modulus if self.wall_youngs_modulus is None else self.wall_youngs_modulus

    @property
    def wall_nu(self) -> float:
        return self.poissons_ratio if self.wall_poissons_ratio is None else self.wall_poissons_ratio


_CELL_COUNT = dict(reason="cell count must be an integer of at least 2", allowed="integer >= 2", ge=2)


class Mesh(_Schema):
    """O-grid pipe mesh (see pycase.mesh)."""

    diameter: float = _positive(0.0304, "pipe diameter, m")
    length: float = _positive(2.5, "pipe length, m")
    n_core: int = _field(8, "cells across the core square", **_CELL_COUNT)
    n_radial: int = _field(12, "cells from the core square to the wall", **_CELL_COUNT)
    n_axial: int = _field(200, "cells along the pipe", **_CELL_COUNT)
    wall_cell: float = _positive(0.26e-3, "first wall-cell thickness, m")
    core_fraction: float = _field(0.44, "core square half-width / R", "core square half-width out of range",
                                  "0.2-0.6 of R", ge=0.2, le=0.6)


class Timing(_Schema):
    dt_cfd: float = _positive(2.0e-4, "CFD step, s")
    dt_dem: float = _positive(2.0e-5, "DEM step, s; the CFD step is a whole multiple of it")
    end_time: float = _positive(4.0, "simulated time, s (a write time)")
    write_interval: float = _positive(0.05, "s between written fields and samples (a multiple of the CFD step)")
    average_start: float = _field(2.0, "start of the averaging window, s")
    average_end: float = _field(4.0, "end of the averaging window, s")
    # OpenFOAM's purgeWrite: older times are deleted as new ones are written.
    # Post-processing needs only the function-object output and the last
    # time; restarts need the last.
    keep_times: int = _field(4, "field times kept on disk (0 keeps every one)", "number of field times to keep",
                             "integer >= 0 (0 keeps all)", ge=0)


class FluidSolver(_Schema):
    """The water's PIMPLE step (system/fvSolution through caseParameters).
    The defaults are what every run before these options used; the cheaper
    settings were measured per step (docs/performance.md) and are judged on
    whole runs by `run-case fluid-solver-study`."""

    momentum_predictor: bool = _field(True, "solve the momentum equation before the pressure correctors "
                                            "(PIMPLE momentumPredictor)")
    n_correctors: int = _field(3, "pressure correctors a CFD step (PIMPLE nCorrectors)",
                               "corrector count out of range", "integer 1-5", ge=1, le=5)
    p_rel_tol: float = _field(0.01, "relative tolerance of each pressure corrector's solve but the last",
                              "relative tolerance out of range", "0 <= relTol < 1", ge=0, lt=1)
    p_final_rel_tol: float = _field(0.0, "relative tolerance of the last pressure corrector's solve (0: to the "
                                         "absolute tolerance, 1e-5)", "relative tolerance out of range",
                                    "0 <= relTol < 1", ge=0, lt=1)


class Sampling(_Schema):
    z_profile: float = _field(2.2, "height of the profile plane, m")
    z_pressure_low: float = _field(1.7, "lower pressure plane, m")
    z_pressure_high: float = _field(2.2, "upper pressure plane, m")
    n_bins: int = _field(10, "equal-area radial bins of the profiles", "radial bin count out of range",
                         "integer 1-100", ge=1, le=100)
    slab_half_width: float = _positive(0.01, "particles within z_profile +- this are sampled, m")
    collision_z_min: float | None = _field(None, "collisions are counted with their contact point above this, m "
                                                 "(unset: the lower pressure plane, the paper's 1.7 m)")
    collision_z_max: float | None = _field(None, "... and below this, m (unset: the upper pressure plane, 2.2 m)")

    @property
    def collision_window(self) -> tuple[float, float]:
        low = self.z_pressure_low if self.collision_z_min is None else self.collision_z_min
        high = self.z_pressure_high if self.collision_z_max is None else self.collision_z_max
        return low, high


def _choice(default: str, choices, doc: str, reason: str):
    """A field whose value is one of `choices` (its Literal type): the error
    lists them."""
    return _field(default, doc, reason, ", ".join(choices))


class CaseConfig(_Schema):
    cv: float = _field(0.025, "inlet solids volume fraction", "solids volume fraction out of range",
                       "0 <= C_v < 60 %", shown_in=("%", 100), ge=0, lt=0.60)
    uf: float = _positive(4.5, "conveying (mean water) velocity, m/s")
    dp: float = _positive(2.0e-3, "particle diameter, m", "mm", shown_in=("mm", 1e3))
    lift: Literal[LIFT_MODELS] = _choice("loth", LIFT_MODELS, "lift set", "unknown lift set")
    pressure_gradient: Literal[PRESSURE_GRADIENT_FORCES] = _choice(
        "full", PRESSURE_GRADIENT_FORCES, "pressure-gradient force", "unknown pressure-gradient force")
    volume_spread: Literal[tuple(VOLUME_SPREADS)] = _choice(
        "axial-spline", VOLUME_SPREADS, "how a particle's volume reaches the cells", "unknown volume spread")
    smoothing_width: float = _field(0.0, "width of the diffusion smoothing of the solids fraction and the exchange "
                                         "fields after the spread: the kernel's standard deviation in particle "
                                         "diameters (0: none; docs/models.md, The volume smoothing)",
                                    "smoothing width out of range", "0 (none) or up to 10 particle diameters",
                                    ge=0, le=10)
    # Readings the paper leaves open (docs/models.md, Readings of the lift, and
    # Turbulence modulation)
    lift_slip: Literal[SLIP_READINGS] = _choice("instantaneous", SLIP_READINGS, "the slip the lift models see",
                                                "unknown reading")
    loth_spin: Literal[LOTH_SPIN_READINGS] = _choice("absolute", LOTH_SPIN_READINGS,
                                                     "the spin of Loth's spin part", "unknown reading")
    modulation_slip: Literal[SLIP_READINGS] = _choice("instantaneous", SLIP_READINGS,
                                                      "the slip of Crowe's Re_p and |u - v|^2", "unknown reading")
    dem_loop: Literal[DEM_LOOPS] = _choice("flat", DEM_LOOPS, "how the DEM sub-steps run", "unknown DEM loop")
    flat_wall: Literal[FLAT_WALLS] = _choice("cylinder", FLAT_WALLS, "the flat DEM loop's wall: the exact round pipe "
                                             "or the mesh's facets (the openfoam loop's wall is the facets)",
                                             "unknown wall")
    preset: Literal[tuple(PRESETS)] = _choice("quick", PRESETS, "the preset the other values came from",
                                              "unknown preset")
    table2_row: int | None = _field(None, "the paper's Table 2 row of C_v, U_f and d (unset: none)",
                                    "no such Table 2 row", f"{min(TABLE2)}-{max(TABLE2)}", ge=min(TABLE2),
                                    le=max(TABLE2))
    n_procs: int = _field(1, "MPI processes (axial decomposition)", "number of MPI processes out of range",
                          "integer 1-64", ge=1, le=64)
    seed: int = _field(1, "seed of the random draws (injection positions, random walk)",
                       "random seed must be a non-negative integer", "integer 0 - 2^31-1", ge=0, lt=2**31)
    turbulence_modulation: bool = _field(True, "Crowe's S_k, S_eps (docs/models.md, Turbulence modulation)")
    wall_function: Literal[tuple(WALL_FUNCTIONS)] = _choice("standard", WALL_FUNCTIONS, "k-epsilon wall treatment",
                                                            "unknown wall treatment")
    material: Material = Field(default_factory=Material)
    mesh: Mesh = Field(default_factory=Mesh)
    timing: Timing = Field(default_factory=Timing)
    sampling: Sampling = Field(default_factory=Sampling)
    fluid_solver: FluidSolver = Field(default_factory=FluidSolver)
    rho_f: float = _positive(WATER_DENSITY, "water density, kg/m^3")
    mu_f: float = _positive(WATER_VISCOSITY, "water viscosity, Pa s")

    # ---- derived quantities (one place for each formula) ----
    @property
    def pipe_area(self) -> float:
        return math.pi * self.mesh.diameter**2 / 4.0

    @property
    def particle_volume(self) -> float:
        return sphere_volume(self.dp)

    @property
    def injection_rate(self) -> float:
        """Particles per second, N = C_v U_f A / V_p (docs/models.md, The case)."""
        return self.cv * self.uf * self.pipe_area / self.particle_volume

    @property
    def pipe_particles(self) -> float:
        """Particles in the pipe once it has filled, at the inlet's loading:
        C_v A L / V_p (a few per cent more in upflow, where the beads lag the
        water)."""
        return self.cv * self.pipe_area * self.mesh.length / self.particle_volume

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
        return self.model_dump()

    @classmethod
    def from_dict(cls, data: dict) -> "CaseConfig":
        """A validated config from case.json's (or a config file's) fields."""
        try:
            return cls.model_validate(data)
        except ValidationError as e:
            raise _config_error(e, cls) from None

    def validate(self) -> "CaseConfig":
        """Check the config as a whole again (after fields were set one by
        one, which pydantic does not check); returns it."""
        type(self).from_dict(self.model_dump(warnings=False))
        return self

    @model_validator(mode="after")
    def _rules_across_fields(self) -> "CaseConfig":
        """What no field can check alone (each field's own type and range
        were checked before)."""
        def need(ok: bool, name: str, value, reason: str, allowed: str):
            if not ok:
                raise ConfigError(name, value, reason, allowed)

        m = self.mesh
        outer = (1 - m.core_fraction) * m.diameter / 2
        need(m.wall_cell * m.n_radial < outer, "mesh.wall_cell", m.wall_cell,
             f"{m.n_radial} wall cells of this thickness do not fit in the {outer * 1e3:.2f} mm outer ring",
             f"< {outer / m.n_radial * 1e3:.3f} mm")
        need(self.dp < m.diameter, "dp", _SIValue(self.dp, self.dp * 1e3, "mm"), "particle is wider than the pipe",
             f"< {m.diameter * 1e3:g} mm (pipe diameter)")
        t = self.timing
        need(t.dt_cfd < t.end_time, "timing.dt_cfd", t.dt_cfd, "CFD step longer than the run", f"< end time {t.end_time} s")
        need(t.dt_dem <= t.dt_cfd, "timing.dt_dem", t.dt_dem, "DEM step longer than the CFD step",
             f"<= dt_cfd ({t.dt_cfd} s)")
        sub_steps = t.dt_cfd / t.dt_dem
        need(abs(sub_steps - round(sub_steps)) < 1e-6 * sub_steps, "timing.dt_dem", t.dt_dem,
             "the CFD step must be a whole multiple of the DEM step", f"dt_cfd / k, e.g. {t.dt_cfd / 10:g} s")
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
        low, high = s.collision_window
        for name, value in (("sampling.collision_z_min", low), ("sampling.collision_z_max", high)):
            need(0 <= value <= m.length, name, value, "collision window outside the pipe",
                 f"0 <= z <= pipe length {m.length} m")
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


# pydantic's type errors -> what the value must be
_TYPE_ERRORS = {"float_type": "a number", "int_type": "an integer", "int_from_float": "an integer",
                "bool_type": "true or false", "string_type": "a string"}
_TABLE_ERRORS = ("model_type", "model_attributes_type", "dict_type")


def _config_error(error: ValidationError, model: type[BaseModel]) -> ConfigError:
    """pydantic's first error as a ConfigError: the field's dotted name, the
    value, and the reason and allowed values its schema field declares."""
    first = error.errors(include_url=False)[0]
    kind, loc, value = first["type"], first["loc"], first["input"]
    cause = (first.get("ctx") or {}).get("error")
    if isinstance(cause, ConfigError):  # from _rules_across_fields
        return cause
    name = ".".join(str(part) for part in loc)
    owner = model
    for part in loc[:-1]:  # the model holding the field: CaseConfig or one of its tables
        owner = owner.model_fields[part].annotation
    if kind == "extra_forbidden":
        return ConfigError(name, value, "unknown key", ", ".join(sorted(owner.model_fields)))
    info = owner.model_fields[loc[-1]]
    if kind in _TABLE_ERRORS:
        return ConfigError(name, value, "must be a table of fields", ", ".join(sorted(info.annotation.model_fields)))
    optional = type(None) in typing.get_args(info.annotation)
    if kind in _TYPE_ERRORS:
        text = _TYPE_ERRORS[kind]
        return ConfigError(name, value, f"must be {text}", text + (" or unset" if optional else ""))
    extra = info.json_schema_extra or {}
    if "shown_in" in extra and isinstance(value, (int, float)):
        unit, factor = extra["shown_in"]
        value = _SIValue(value, value * factor, unit)
    return ConfigError(name, value, extra.get("reason", first["msg"]), extra.get("allowed", first["msg"]))


def schema_fields() -> list[dict]:
    """The config file's fields from the JSON schema, in order, for the
    docs: key (dotted for a table's), type, default, allowed, meaning."""
    schema = CaseConfig.model_json_schema()
    rows = []

    def walk(properties: dict, prefix: str) -> None:
        for key, prop in properties.items():
            ref = prop.get("$ref") or next((p["$ref"] for p in prop.get("allOf", ()) if "$ref" in p), None)
            if ref:
                walk(schema["$defs"][ref.split("/")[-1]]["properties"], f"{prefix}{key}.")
                continue
            kinds = [p.get("type") for p in prop.get("anyOf", [prop])]
            rows.append({"key": prefix + key,
                         "type": " or ".join("unset" if k == "null" else k or "string" for k in kinds),
                         "default": "unset" if prop.get("default") is None else json.dumps(prop["default"]),
                         "allowed": prop.get("allowed", ""), "meaning": prop.get("description", "")})

    walk(schema["properties"], "")
    return rows


def _merge(base: dict, over: dict) -> dict:
    out = dict(base)
    for key, value in over.items():
        out[key] = _merge(out.get(key, {}), value) if isinstance(value, dict) else value
    return out


def case_in_si(table2_row: int | None = None, cv_percent: float | None = None, uf: float | None = None,
               dp_mm: float | None = None) -> dict:
    """The case as the CLI takes it, a Table 2 row or C_v in %, U_f in m/s and
    d in mm, as make_config's SI keywords; a row given with any of the three
    is refused (the row sets them)."""
    if table2_row is not None and any(v is not None for v in (cv_percent, uf, dp_mm)):
        raise ConfigError("case", table2_row, "a Table 2 row sets C_v, U_f and d itself",
                          "either --case N or --cv/--uf/--dp")
    return dict(table2_row=table2_row, cv=None if cv_percent is None else cv_percent / 100.0, uf=uf,
                dp=None if dp_mm is None else dp_mm / 1000.0)


def make_config(preset: str = "quick", *, table2_row: int | None = None, cv: float | None = None,
                uf: float | None = None, dp: float | None = None, end_time: float | None = None,
                lift: str | None = None, n_procs: int | None = None, dt_dem: float | None = None,
                dt_cfd: float | None = None, window: float | None = None,
                seed: int | None = None, turbulence_modulation: bool | None = None,
                wall_function: str | None = None, pressure_gradient: str | None = None,
                volume_spread: str | None = None, smoothing_width: float | None = None,
                lift_slip: str | None = None, loth_spin: str | None = None,
                modulation_slip: str | None = None, dem_loop: str | None = None,
                flat_wall: str | None = None) -> CaseConfig:
    """A validated config from a preset, optionally a Table 2 row, and overrides (SI)."""
    if preset not in PRESETS:
        raise ConfigError("preset", preset, "unknown preset", ", ".join(PRESETS))
    data = _merge({"preset": preset}, PRESETS[preset])
    if n_procs is not None:
        data["n_procs"] = n_procs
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
                        ("volume_spread", volume_spread), ("smoothing_width", smoothing_width),
                        ("lift_slip", lift_slip), ("loth_spin", loth_spin),
                        ("modulation_slip", modulation_slip), ("dem_loop", dem_loop), ("flat_wall", flat_wall)):
        if value is not None:
            data[name] = value
    if end_time is not None or window is not None:
        _set_timing(data.setdefault("timing", {}), end_time, window)
    return CaseConfig.from_dict(data)


def _set_timing(timing: dict, end_time: float | None, window: float | None) -> None:
    """Set a timing dict's end time and averaging window in place: the window
    ends at the end time; its length is kept unless given (cut at t = 0 for a
    run shorter than the window)."""
    base = _merge(Timing().model_dump(), timing)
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
    return CaseConfig.from_dict(data)


def load_config_file(path) -> "CaseConfig":
    """A case from a TOML file with case.json's schema (SI units): the file's
    `preset` (default quick) gives every value the file does not set; unknown
    keys are errors."""
    path = Path(path)
    try:
        data = tomllib.loads(path.read_text())
    except FileNotFoundError:
        raise ConfigError("config", str(path), "no such file", "a TOML file with case.json's fields") from None
    except tomllib.TOMLDecodeError as e:
        raise ConfigError("config", str(path), f"not valid TOML ({e})", "TOML, e.g. cv = 0.025") from None
    preset = data.get("preset", "quick")
    if not isinstance(preset, str) or preset not in PRESETS:
        raise ConfigError("preset", preset, "unknown preset", ", ".join(PRESETS))
    base = CaseConfig.from_dict(_merge({"preset": preset}, PRESETS[preset])).to_dict()
    return CaseConfig.from_dict(_merge(base, data))
