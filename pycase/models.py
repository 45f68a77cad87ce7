"""The compiled correlations from Python: `run-case models eval` and `models plot`.

Every number comes from the C++ (openfoam/tests/correlationsEval, built from
pipeCfdDem/correlations/pipeCorrelations.H); nothing is recomputed here.
"""
from __future__ import annotations

import json
import subprocess

from . import foamenv

# model -> the inputs it takes (CLI option names, as in docs/models.md)
MODELS = {
    "difelice": ("re",),
    "loth": ("re", "omega_star", "spin_star"),
    "saffman-mei": ("re", "beta"),
    "magnus": ("re", "re_r"),
    "torque": ("re_r",),
    "crowe": ("re",),
}
EVAL_APP = foamenv.PLATFORMS / "bin" / "correlationsEval"


class ModelInputError(ValueError):
    pass


def evaluate(model: str, **inputs: float) -> dict:
    """Coefficients of one model at one point, as the C++ computes them."""
    if model not in MODELS:
        raise ModelInputError(f"model = {model!r}: unknown model; allowed: {', '.join(MODELS)}")
    for name, value in inputs.items():
        if name not in MODELS[model]:
            raise ModelInputError(f"{name.replace('_', '-')} does not apply to {model}; "
                                  f"allowed: {', '.join('--' + n.replace('_', '-') for n in MODELS[model])}")
        if not (isinstance(value, (int, float)) and value >= 0):
            raise ModelInputError(f"{name.replace('_', '-')} = {value!r}: must be a number >= 0")
    if not EVAL_APP.exists():
        raise foamenv.FoamNotBuilt(f"{EVAL_APP} does not exist: run `make build`")
    args = [str(EVAL_APP), model]
    for name, value in inputs.items():
        args += ["--" + name.replace("_", "-"), repr(float(value))]
    out = subprocess.run(args, capture_output=True, text=True, check=True, env=foamenv.environment())
    return json.loads(out.stdout)


def plot(path) -> None:
    """Lift coefficient curves: Loth against Saffman-Mei (shear), Loth spin lift."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    re = np.logspace(-1, 3, 60)
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(11, 4.2))
    for omega_star, colour in zip((0.05, 0.2, 0.5), ("C0", "C1", "C2")):
        loth = [evaluate("loth", re=r, omega_star=omega_star)["C_L_shear"] for r in re]
        sm = [evaluate("saffman-mei", re=r, beta=omega_star / 2)["C_L_equivalent"] for r in re]
        ax1.semilogx(re, loth, color=colour, label=f"Loth, ω* = {omega_star}")
        ax1.semilogx(re, sm, color=colour, ls="--", label=f"Saffman–Mei, ω* = {omega_star}")
    ax1.axhline(0, color="k", lw=0.5)
    ax1.set(xlabel="particle Reynolds number Re_p (–)", ylabel="shear lift coefficient C_L,ω (–)",
            title="Shear lift", ylim=(-0.2, 1.5))
    ax1.legend(fontsize=7)
    spin = np.linspace(0, 5, 41)
    for r, colour in zip((1, 10, 100, 1000), ("C0", "C1", "C2", "C3")):
        ax2.plot(spin, [evaluate("loth", re=r, spin_star=s)["C_L_spin"] for s in spin], color=colour,
                 label=f"Loth, Re_p = {r}")
    ax2.plot(spin, spin, "k:", label="Rubinow–Keller (C_L = Ω*)")
    ax2.set(xlabel="dimensionless spin Ω* = |Ω_p| d/|u_r| (–)", ylabel="spin lift coefficient C_L,Ω (–)",
            title="Spin lift")
    ax2.legend(fontsize=7)
    fig.suptitle("Lift coefficients from the compiled correlations (pipeCorrelations.H)", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
