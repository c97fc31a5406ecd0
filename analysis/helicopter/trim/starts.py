"""Trims started far from the solution: Newton from offset initial guesses, each start's outcome as a record."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Sequence

import numpy as np

from analysis.helicopter.trim.assembly import assemble
from analysis.helicopter.trim.problems import TrimProblem
from analysis.helicopter.trim.solve import TrimError, TrimResult, trim

__all__ = ["START_COLUMNS", "OFFSET_UNIT", "OFFSET_VARIABLES", "FarStart", "far_starts"]

#: Headers of :meth:`FarStart.row`.
START_COLUMNS = ["offset [×10 deg]", "draw [-]", "outcome", "iterations [-]", "evaluations [-]", "remark"]

#: One unit of offset [rad]: 10 deg.
OFFSET_UNIT = 10 / (180 / math.pi)

#: The variables offset in a far start, and each one's share of :data:`OFFSET_UNIT` [-]: the collective's is half.
OFFSET_VARIABLES = {k: (1 if k != "theta_c" else 0.5)
                    for k in ("theta_c", "theta_1c", "theta_1s", "theta_cr", "phi", "theta")}


@dataclass(frozen=True)
class FarStart:
    """One Newton trim from an offset initial guess.

    Attributes
    ----------
    scale : float
        The offset, in units of :data:`OFFSET_UNIT` (10 deg; the collective: 5 deg) [-].
    draw : int
        Which random draw of the signs at this scale (1, 2, ...).
    converged : bool
        Whether Newton converged.
    iterations : int
        Newton iterations, to convergence or to the failure [-].
    n_evals : int or None
        Model evaluations of a converged trim [-] (None for a failure).
    difference : float
        Largest difference of the trim variables from the reference trim [rad] (NaN for a failure).
    reason : str
        Why a failed start stopped (:data:`~analysis.numerics.newton.REASONS`), ``""`` when it converged.
    last_residual : float
        Residual 2-norm of the last iterate of a failure [m/s², rad/s²] (NaN when converged).
    last_throttle : float
        Throttle of the last iterate of a failure [-] (NaN when converged).
    last_CT_ratio : float
        Main rotor ``C_T / C_T,max`` of the last iterate of a failure [-] (NaN when converged).
    """

    scale: float
    draw: int
    converged: bool
    iterations: int
    n_evals: int | None
    difference: float
    reason: str
    last_residual: float
    last_throttle: float
    last_CT_ratio: float

    def same(self, tol: float = 1e-7) -> bool:
        """Whether it converged to the reference trim, every variable within ``tol`` [rad]."""
        return self.converged and self.difference < tol

    def row(self) -> list:
        """The record as a table row with :data:`START_COLUMNS`."""
        if self.converged:
            remark = "same trim" if self.same() else f"another solution (Δ = {self.difference:.3g})"
            return [self.scale, self.draw, "converged", self.iterations, self.n_evals, remark]
        return [self.scale, self.draw, "failed", self.iterations, "–",
                f"{self.reason} (last residual norm {self.last_residual:.3g}); last iterate: throttle "
                f"{self.last_throttle:.3f}, C_T/C_T,max {self.last_CT_ratio:.2f}"]

    def to_record(self) -> dict:
        """The fields by name (NaN and None as they are)."""
        return dict(self.__dict__)


def far_starts(problem: TrimProblem, heli, ref: TrimResult, scales: Sequence[float], draws: int = 2,
               seed: int = 3) -> list[FarStart]:
    """Trim ``problem`` by Newton from guesses offset from the reference trim, signs drawn at random per variable.

    Each variable ``k`` of :data:`OFFSET_VARIABLES` starts at ``ref[k] + scale * OFFSET_UNIT * s_k * share_k``
    [rad] with ``s_k = +-1``
    drawn from ``numpy.random.default_rng(seed)`` (in the order scale, draw, variable), the tilts ``a1, b1`` at 0,
    every other variable at its reference value.

    Parameters
    ----------
    problem : TrimProblem
        The trim to solve (the reference's condition).
    heli : object
        The model, as for :func:`~analysis.helicopter.trim.solve.trim`.
    ref : TrimResult
        The solution the starts are offset from.
    scales : sequence of float
        Offsets in units of :data:`OFFSET_UNIT` [-].
    draws : int
        Starts per scale.
    seed : int
        Seed of the signs.

    Returns
    -------
    list of FarStart
        One record per start, in the order scale, draw.
    """
    rng = np.random.default_rng(seed)
    out = []
    for scale in scales:
        for rep in range(draws):
            x0 = dict(ref.values)
            for k, share in OFFSET_VARIABLES.items():
                x0[k] = ref.values[k] + scale * OFFSET_UNIT * rng.choice([-1, 1]) * share
            for k in ("a1", "b1"):
                x0[k] = 0.0
            try:
                r = trim(problem, heli, x0=x0)
            except TrimError as exc:
                last = exc.result.history[-1]
                Xl, Ul = assemble(problem, heli, last["x"])
                ol = heli.outputs(Xl, Ul)
                out.append(FarStart(scale, rep + 1, False, len(exc.result.history) - 1, None, float("nan"),
                                    exc.reason, last["residual_norm"], ol["throttle"],
                                    ol["C_T_mr"] / heli.params.C_T_max_mr))
                continue
            out.append(FarStart(scale, rep + 1, True, r.iterations, r.n_evals, float(np.max(np.abs(r.x - ref.x))),
                                "", float("nan"), float("nan"), float("nan")))
    return out
