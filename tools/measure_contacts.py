"""Measure the contact models' restitution, energy and contact times (the
numbers in docs/models.md, Contacts).  Not a test: run it by hand,
    .venv/bin/python tools/measure_contacts.py
(needs `make build`; a few seconds).  Uses the helpers of test_contacts.py."""
import pathlib
import sys
import tempfile

import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1] / "tests" / "models"))
import test_contacts as T  # noqa: E402


def main() -> None:
    for v in (0.1, 1.0):
        for e in (0.85, 1.0):
            case, cfg, w, st = T.fire_at_wall(pathlib.Path(tempfile.mkdtemp()), v, e=e)
            after = st[-1][1][0]
            duration = np.count_nonzero(T.wall_overlaps(st, cfg, w) > 0) * T.FINE
            th = T.hertz_time(T.MASS, T.R, v)
            print(f"wall {v:g} m/s, e {e:g}: rebound {-(after[T.VEL] @ w) / v:.4f}, "
                  f"KE ratio {after[T.VEL] @ after[T.VEL] / v**2:.5f}, contact {duration:.4e} s = {duration / th:.4f} T_h")
            case, n, st = T.pair_states(pathlib.Path(tempfile.mkdtemp()), v, e=e)
            a = st[-1][1]
            duration = sum(T.separation(r, n) < T.D for _, r, *_ in st) * T.FINE
            th = T.hertz_time(T.MASS / 2, T.R / 2, v)
            print(f"pair {v:g} m/s, e {e:g}: rebound {((a[1, T.VEL] - a[0, T.VEL]) @ n) / v:.4f}, "
                  f"contact {duration:.4e} s = {duration / th:.4f} T_h")
    for e in (0.85, 1.0):
        case, n, st = T.pair_states(pathlib.Path(tempfile.mkdtemp()), 1.0, e=e, dt_cfd=T.PAPER_CFD, dt_dem=T.PAPER_DEM)
        a = st[-1][1]
        print(f"pair 1 m/s, e {e:g}, paper's 2e-5 s step: rebound {(a[1, T.VEL] - a[0, T.VEL]) @ n:.4f}, "
              f"KE ratio {sum(a[i, T.VEL] @ a[i, T.VEL] for i in range(2)) / 0.5:.5f}")
    case, cfg, w, st = T.fire_at_wall(pathlib.Path(tempfile.mkdtemp()), 4.5, dt=T.PAPER_DEM, steps=40)
    print(f"wall 4.5 m/s, paper's 2e-5 s step: rebound {-(st[-1][1][0][T.VEL] @ w) / 4.5:.4f}")


if __name__ == "__main__":
    main()
