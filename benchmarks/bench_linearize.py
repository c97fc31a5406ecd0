"""Benchmark of one linearization of the trimmed X-Cell: `python benchmarks/bench_linearize.py`.

Reports model evaluations and wall time of one 8-state linearization (central and forward differences, eq. 3.7),
of the full 12-state model with rotor states, of the Richardson reference used by the step-size study, and of the
hover-to-top-speed sweep of trims and linearizations. Numbers only; nothing is asserted. An "evaluation"
of the 8-state model is one call of ``Helicopter.rigid_body_f``, which itself iterates the flapping to its steady
value (several passes through the force model), hence its higher cost per evaluation than the full model's ``f``.
"""


import numpy as np

from analysis.helicopter.linmodel import linearize_full, linearize_sweep, linearize_trim
from analysis.numerics.stepstudy import richardson_jacobian
from analysis.helicopter.trim import level_flight, trim
from analysis.helicopter.xcell import Helicopter
from timing import best


def main():
    heli = Helicopter()
    for V in (0.0, 10.0):
        r = trim(level_flight(V), heli)
        X, U = r
        t, _ = best(lambda: heli.rigid_body_f(X[:8], U), number=200)
        print(f"V = {V:4.1f} m/s  rigid_body_f (quasi-static):   {t * 1e6:8.1f} us per evaluation")
        for scheme in ("central", "forward"):
            t, m = best(lambda: linearize_trim(r, heli, scheme=scheme), number=10)
            print(f"V = {V:4.1f} m/s  8-state linearization {scheme:7s}: {t * 1e3:8.2f} ms  {m.n_evals:3d} evaluations")
        t, m = best(lambda: linearize_full(r, heli), number=10)
        print(f"V = {V:4.1f} m/s  12-state (rotor states kept):   {t * 1e3:8.2f} ms  {m.n_evals:3d} evaluations")
        z0 = np.concatenate([X[:8], U])
        t, R = best(lambda: richardson_jacobian(lambda z: heli.rigid_body_f(z[:8], z[8:]), z0, np.full(12, 1e-3)),
                    repeat=3)
        print(f"V = {V:4.1f} m/s  Richardson reference [A B]:     {t * 1e3:8.2f} ms  {R.n_evals:3d} evaluations")
    t, (models, cont) = best(lambda: linearize_sweep(heli, np.arange(0.0, 30.0 + 1e-9, 1.0)), repeat=3)
    n = len(models)
    print(f"sweep 0..{models[-1].V:g} m/s at 1 m/s, trim + linearize: {t * 1e3:8.1f} ms  {n} conditions "
          f"({t / n * 1e3:.2f} ms each), {cont.n_evals + sum(m.n_evals for m in models)} evaluations")


if __name__ == "__main__":
    main()
