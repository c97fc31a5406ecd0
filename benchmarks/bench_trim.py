"""Benchmark of the nonlinear model and the trim engine against scipy.optimize.root: `python benchmarks/bench_trim.py`.

Reports one model evaluation; the hover trim by every method of ``analysis.numerics.newton.solve`` (Newton, chord, Broyden,
Gauss-Newton) and by ``scipy.optimize.root`` (MINPACK ``hybr`` and ``lm``) on the same residual function, with
iterations, model evaluations, wall time and final residual; the evaluations and time each needs to reach the same
residual; and the hover-to-V_ne continuation at 1 kt steps (the project's with Jacobian reuse and a secant
predictor, scipy's from the previous solution). Numbers only; nothing is asserted. Times are best-of-several wall
times of the solver on the residual (the trim's result object, which costs one more evaluation, is left out for
all alike).
"""


import numpy as np
from scipy.optimize import root

from analysis.numerics.newton import solve
from analysis.helicopter.trim import KNOT, continuation, level_flight, residual_function, trim
from analysis.helicopter.xcell import Helicopter
from timing import best

XTOLS = (1e-6, 1e-8, 1e-10, 1e-12, 1e-13)     # scipy hybr/lm step tolerances tried [-]


def scipy_solve(residual, x0, method, xtol):
    """scipy.optimize.root on the residual; returns (x, n_evals, final residual norm)."""
    n = [0]

    def fun(x):
        n[0] += 1
        return residual(x)

    opts = {"xtol": xtol} if method in ("hybr", "lm") else {}
    sol = root(fun, x0, method=method, options=opts)
    return sol.x, n[0], float(np.linalg.norm(residual(sol.x)))


def main():
    heli = Helicopter()
    X, U = trim(level_flight(0.0), heli)
    t, _ = best(lambda: heli.f(X, U), number=2000)
    print(f"model evaluation f(X, U):        {t * 1e6:8.1f} us")
    t, _ = best(lambda: heli.rigid_body_f(X[:8], U), number=200)
    print(f"rigid-body f (quasi-static):     {t * 1e6:8.1f} us")

    prob = level_flight(0.0)
    res, names, steps, guess, _ = residual_function(prob, heli)
    t_eval, _ = best(lambda: res(guess), number=500)
    print(f"trim residual (assemble + f):    {t_eval * 1e6:8.1f} us")
    print("\nhover trim from the declared guess, tolerance of the problem (||Y|| < 1e-9):")
    print(f"  {'method':26s} {'iter':>5s} {'evals':>6s} {'time [ms]':>10s} {'residual':>10s}")
    for method in ("newton", "chord", "broyden", "gauss-newton"):
        t, r = best(lambda: solve(res, guess, steps, method=method, tol=prob.tol, max_iter=prob.max_iter,
                                  minimum_norm=False), number=10)
        print(f"  {'project ' + method:26s} {r.iterations:5d} {r.n_evals:6d} {t * 1e3:10.3f} "
              f"{np.linalg.norm(r.residual):10.2e}")
    for method, xtol in (("hybr", 1e-13), ("hybr", 1.49012e-08), ("lm", 1.49012e-08)):
        t, (x, n, rn) = best(lambda: scipy_solve(res, guess, method, xtol), number=10)
        print(f"  {f'scipy {method} xtol={xtol:.0e}':26s} {'':5s} {n:6d} {t * 1e3:10.3f} {rn:10.2e}")

    print("\nsame residual: evaluations and time to reach ||Y|| below the threshold (scipy: loosest xtol of "
          f"{list(XTOLS)} that reaches it):")
    print(f"  {'threshold':>9s}  {'project broyden':>28s}  {'scipy hybr':>34s}  {'scipy lm':>34s}")
    for tau in (1e-9, 1e-12):
        t, r = best(lambda: solve(res, guess, steps, method="broyden", tol=tau), number=10)
        cells = [f"{r.n_evals:3d} ev {t * 1e3:6.3f} ms {np.linalg.norm(r.residual):8.1e}"]
        for method in ("hybr", "lm"):
            for xtol in XTOLS:
                x, n, rn = scipy_solve(res, guess, method, xtol)
                if rn < tau:
                    t, _ = best(lambda: scipy_solve(res, guess, method, xtol), number=10)
                    cells.append(f"{n:3d} ev {t * 1e3:6.3f} ms {rn:8.1e} xtol {xtol:.0e}")
                    break
            else:
                cells.append("not reached")
        print(f"  {tau:9.0e}  {cells[0]:>28s}  {cells[1]:>34s}  {cells[2]:>34s}")

    V_ne = heli.params.V_ne
    speeds = np.arange(0.0, V_ne / KNOT + 1e-9, 1.0) * KNOT
    print(f"\nhover-to-V_ne continuation at 1 kt ({len(speeds)} speeds up to {V_ne / KNOT:.0f} kt; every method stops "
          "where the trim ceases to exist):")
    print(f"  {'method':40s} {'trims':>5s} {'evals':>6s} {'ev/trim':>7s} {'time [ms]':>10s} {'max residual':>12s} "
          f"{'stop [kt]':>9s}")
    for label, kw in (("project newton", {"method": "newton"}),
                      ("project chord, Jacobian reused", {"method": "chord"}),
                      ("project broyden, Jacobian reused", {"method": "broyden"}),
                      ("project broyden, reused + secant predictor", {"method": "broyden", "predictor": "secant"})):
        t, c = best(lambda: continuation(level_flight(), heli, speeds, **kw), repeat=3)
        n = len(c.results)
        print(f"  {label:40s} {n:5d} {c.n_evals:6d} {c.n_evals / n:7.1f} {t * 1e3:10.1f} "
              f"{max(r.residual_norm for r in c.results):12.2e} "
              f"{c.failed_speed / KNOT if c.failed_speed else float('nan'):9.0f}")

    def scipy_sweep(method, xtol):
        x, n_all, worst, n_ok, stop = None, 0, 0.0, 0, float("nan")
        for V in speeds:
            r_V, _, _, g_V, _ = residual_function(level_flight(float(V)), heli)
            xs, n, rn = scipy_solve(r_V, g_V if x is None else x, method, xtol)
            if not rn < 1e-9:                          # the failing speed's evaluations are not counted (as ours)
                stop = V / KNOT
                break
            x, worst, n_ok, n_all = xs, max(worst, rn), n_ok + 1, n_all + n
        return n_ok, n_all, worst, stop

    for method, xtol in (("hybr", 1e-10), ("hybr", 1e-13), ("lm", 1e-6)):
        t, (n, n_all, worst, stop) = best(lambda: scipy_sweep(method, xtol), repeat=3)
        print(f"  {f'scipy {method} xtol={xtol:.0e}, from previous':40s} {n:5d} {n_all:6d} {n_all / max(n, 1):7.1f} "
              f"{t * 1e3:10.1f} {worst:12.2e} {stop:9.0f}")


if __name__ == "__main__":
    main()
