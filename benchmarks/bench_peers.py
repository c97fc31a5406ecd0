"""The project's trim and linearization against python-control on the same X-Cell model: `python benchmarks/bench_peers.py`.

python-control's route, as a user would take it: the model wrapped as a ``control.NonlinearIOSystem`` (13 states,
4 inputs, outputs the earth-axes velocity), trimmed by ``control.find_operating_point`` (scipy.optimize.root on the
free states and inputs: p, q, r, psi and the rotor speed fixed, the derivatives of u, w, q, v, p, r, a1, b1, Omega
and the earth velocity (V, 0, 0) constrained: 12 unknowns, 12 equations), then linearized by ``control.linearize``
(forward differences with an absolute step 1e-6). The project's route: ``analysis.helicopter.trim.trim`` of the Table 3.1 level
row (the same 9 remaining unknowns once the flight path fixes u, v, w) and ``analysis.helicopter.linmodel.linearize_full``
(central differences, scaled steps). Both are compared on the same targets and the same residual (the constrained
derivatives and the velocity error at the solution, SI units), and their A and B against each other and against a
Richardson-extrapolated reference (``analysis.numerics.stepstudy``). An evaluation is one call of the model's ``f``. Times
are best-of-several wall times. Numbers only; nothing is asserted.
"""


import numpy as np
import control

from analysis.helicopter.linmodel import FULL_STATES, linearize_full
from analysis.numerics.stepstudy import relative_error, richardson_jacobian
from analysis.helicopter.trim import earth_from_body, level_flight, trim
from analysis.helicopter.xcell import INPUTS, STATES, Helicopter
from timing import best

FIXED = ("p", "q", "r", "psi", "Omega")                               # held states
DERIVS = ("u", "w", "q", "v", "p", "r", "a1", "b1", "Omega")          # derivatives driven to zero
IX = [STATES.index(s) for s in FIXED]
IDX = [STATES.index(s) for s in DERIVS]
I = {s: k for k, s in enumerate(STATES)}


class Counted:
    """The model's f with a call counter."""

    def __init__(self, heli):
        self.heli, self.n = heli, 0

    def f(self, X, U):
        self.n += 1
        return self.heli.f(X, U)


def velocity_earth(X):
    """Earth-axes velocity (north, east, down) [m/s] of a state."""
    return np.array(earth_from_body(X[I["phi"]], X[I["theta"]], X[I["psi"]], (X[I["u"]], X[I["v"]], X[I["w"]])))


def io_system(model: Counted) -> control.NonlinearIOSystem:
    return control.nlsys(lambda t, x, u, params: model.f(x, u), lambda t, x, u, params: velocity_earth(x),
                         states=list(STATES), inputs=list(INPUTS), outputs=["v_north", "v_east", "v_down"],
                         name="xcell60")


def common_residual(heli, X, U, V):
    """The constrained derivatives and the velocity error at (X, U) [m/s^2, rad/s^2, m/s] (2-norm)."""
    xd = heli.f(X, U)
    return float(np.linalg.norm(np.concatenate([xd[IDX], velocity_earth(X) - [V, 0.0, 0.0]])))


def main():
    heli = Helicopter()
    model = Counted(heli)
    sys = io_system(model)
    print(f"python-control {control.__version__}; X-Cell 60 model, {len(STATES)} states, {len(INPUTS)} inputs\n")
    print("trim, level flight (Table 3.1 row 1), from the default guess (theta_c = theta_cr = 0.1 rad, rest 0):")
    print(f"  {'V [m/s]':>7s}  {'method':44s} {'evals':>6s} {'time [ms]':>10s} {'residual':>10s} "
          f"{'max |dX|, |dU| vs project':>26s}")
    trims = {}
    for V in (0.0, 10.0, 20.0):
        ref = trim(level_flight(V, tol=1e-12), heli, method="newton")
        trims[V] = ref
        for method in ("newton", "broyden"):
            t, r = best(lambda: trim(level_flight(V), heli, method=method), number=5)
            X, U = r
            print(f"  {V:7.1f}  {'project trim, ' + method:44s} {r.n_evals + 1:6d} {t * 1e3:10.2f} "
                  f"{common_residual(heli, X, U, V):10.2e} {np.abs(X - ref.X).max():12.1e} "
                  f"{np.abs(U - ref.U).max():12.1e}")
        x0 = heli.default_state()
        x0[I["u"]] = V
        u0 = np.array([0.1, 0.0, 0.0, 0.1])
        for label, kw in (("control.find_operating_point (hybr)", {}),
                          ("control.find_operating_point (hybr, xtol 1e-13)",
                           {"root_kwargs": {"options": {"xtol": 1e-13}}})):
            def run():
                model.n = 0
                op = control.find_operating_point(sys, x0, u0, [V, 0.0, 0.0], output_indices=[0, 1, 2],
                                                  state_indices=IX, deriv_indices=IDX, return_result=True, **kw)
                return op, model.n
            t, (op, n) = best(run, number=3)
            if op.states is None or not op.result.success:
                print(f"  {V:7.1f}  {label:44s} {n:6d} {t * 1e3:10.2f}   failed: {op.result.message}")
                continue
            X, U = np.asarray(op.states), np.asarray(op.inputs)
            print(f"  {V:7.1f}  {label:44s} {n:6d} {t * 1e3:10.2f} {common_residual(heli, X, U, V):10.2e} "
                  f"{np.abs(X - ref.X).max():12.1e} {np.abs(U - ref.U).max():12.1e}")
    print("  (project evaluations include the one for the trim's output quantities)")

    print("\nlinearization about the trim, 12 states (heading dropped) and 4 inputs:")
    print(f"  {'V [m/s]':>7s}  {'method':44s} {'evals':>6s} {'time [ms]':>10s} {'err A':>9s} {'err B':>9s}"
          f" {'A vs project':>12s} {'B vs project':>12s}")
    keep = [STATES.index(s) for s in FULL_STATES]
    for V, r in trims.items():
        X, U = r

        def f_z(z):
            Xf = X.copy()
            Xf[keep] = z[:len(keep)]
            return heli.f(Xf, z[len(keep):])[keep]

        ref = richardson_jacobian(f_z, np.concatenate([X[keep], U]), np.full(len(keep) + 4, 1e-3), levels=4)
        A_ref, B_ref = ref.J[:, :len(keep)], ref.J[:, len(keep):]
        t, lin = best(lambda: linearize_full(r, heli), number=5)
        rel = lambda M, R: relative_error(M, R)[0]  # noqa: E731  (row-relative, see analysis.numerics.stepstudy)
        print(f"  {V:7.1f}  {'project linearize_full (central)':44s} {lin.n_evals:6d} {t * 1e3:10.2f} "
              f"{rel(lin.A, A_ref):9.1e} {rel(lin.B, B_ref):9.1e} {'':>12s} {'':>12s}")
        for eps in (1e-6, 1e-8):
            def run():
                model.n = 0
                return control.linearize(sys, X, U, eps=eps), model.n
            t, (ss, n) = best(run, number=5)
            A_pc, B_pc = np.asarray(ss.A)[np.ix_(keep, keep)], np.asarray(ss.B)[keep]
            print(f"  {V:7.1f}  {f'control.linearize (forward, eps {eps:.0e})':44s} {n:6d} {t * 1e3:10.2f} "
                  f"{rel(A_pc, A_ref):9.1e} {rel(B_pc, B_ref):9.1e} {rel(A_pc, lin.A):12.1e} "
                  f"{rel(B_pc, lin.B):12.1e}")
    print("  err: largest entry error relative to the largest entry of its row, against the Richardson reference;"
          "\n  vs project: the same measure of the difference between the two matrices")


if __name__ == "__main__":
    main()
