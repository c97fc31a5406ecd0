"""Benchmark of the nonlinear model and the trim engine: `python benchmarks/bench_trim.py`.

Reports one model evaluation, one hover trim (Newton, chord, scipy.optimize.root, with evaluation counts) and the
hover-to-V_ne continuation at 1 kt steps. Targets (issue 5): a trim point < 10 ms, the sweep < 1 s.
"""


import numpy as np

from analysis.trim import KNOT, continuation, level_flight, trim, trim_scipy
from analysis.xcell import Helicopter
from timing import best


def main():
    heli = Helicopter()
    X, U = trim(level_flight(0.0), heli)
    t, _ = best(lambda: heli.f(X, U), number=2000)
    print(f"model evaluation f(X, U):        {t * 1e6:8.1f} us")
    t, _ = best(lambda: heli.rigid_body_f(X[:8], U), number=200)
    print(f"rigid-body f (quasi-static):     {t * 1e6:8.1f} us")
    for method in ("newton", "chord"):
        t, r = best(lambda: trim(level_flight(0.0), heli, method=method), number=10)
        print(f"hover trim, {method:6s}:             {t * 1e3:8.2f} ms  {r.iterations:3d} iterations "
              f"{r.n_evals:4d} evaluations")
    t, r = best(lambda: trim_scipy(level_flight(0.0), heli), number=10)
    print(f"hover trim, scipy root (hybr):   {t * 1e3:8.2f} ms  {r.n_evals:4d} evaluations")
    V_ne = heli.params.V_ne
    speeds = np.arange(0.0, V_ne / KNOT + 1e-9, 1.0) * KNOT
    t, c = best(lambda: continuation(level_flight(), heli, speeds), repeat=3)
    n = len(c.results)
    print(f"continuation 0..{V_ne / KNOT:.0f} kt at 1 kt:     {t * 1e3:8.1f} ms  {n} trims "
          f"({t / max(n, 1) * 1e3:.2f} ms each), {c.n_evals} evaluations; stopped at "
          f"{c.failed_speed / KNOT if c.failed_speed else float('nan'):.0f} kt")


if __name__ == "__main__":
    main()
