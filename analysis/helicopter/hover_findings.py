"""The hover case study's findings as records: the common moment arm, the basin, the printed entries, the ranks."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Mapping

import numpy as np

from analysis.helicopter.hover_entries import disagreeing_entries, printed_decimals

__all__ = ["common_factor", "largest_leading", "BasinStudy", "basin_study", "EntryFindings", "entry_findings",
           "claimed_rank"]


def common_factor(ratios: Mapping[str, np.ndarray]) -> float:
    """The mean of the ``c2`` and ``c1`` ratios of the moment to the force polynomials, a common moment arm.

    ``mean(r_c2, r_c1)`` over every pair (:func:`analysis.helicopter.hover_studies.moment_force_ratios`); the
    constant terms ``c0``, rounded to 3-4 digits in the source, are left out.

    Parameters
    ----------
    ratios : mapping
        Pair name -> the three ratios ``(c2, c1, c0)`` [-].

    Returns
    -------
    float
        The factor [-].
    """
    return np.mean([v[:2] for v in ratios.values()])


def largest_leading(parameter, n: int = 2) -> float:
    """The largest magnitude among the first ``n`` coefficients ``(c2, c1, ...)`` of a parameter polynomial.

    Parameters
    ----------
    parameter : analysis.helicopter.hover_case.Parameter
        The polynomial ``factor * (c2 theta_o^2 + c1 theta_o + c0)``.
    n : int
        How many leading coefficients [-].

    Returns
    -------
    float
        ``max(abs(c_k))`` over them [unstated units].
    """
    return max(abs(c) for c in parameter.coefficients[:n])


@dataclass(frozen=True)
class BasinStudy:
    """Newton's method from random starts in two boxes around the text's equilibrium.

    Attributes
    ----------
    rng : numpy.random.Generator
        The generator after both boxes' draws (the chapter continues with it).
    roots : numpy.ndarray
        ``theta_o`` of the other equilibria on the collective axis [unstated units].
    nearest : float
        ``min(abs(roots))``, the distance to the nearest other equilibrium [unstated units].
    nearest_root : float
        That root, signed [unstated units].
    known : numpy.ndarray
        ``theta_o`` of the three known equilibria: 0, then ``roots`` [unstated units].
    small, large : analysis.helicopter.hover_equilibrium.Basin
        The counts in the box of a tenth and of four tenths of ``nearest``.
    """

    rng: object
    roots: np.ndarray
    nearest: float
    nearest_root: float
    known: np.ndarray
    small: object
    large: object

    def summary(self) -> str:
        """Where the starts of the large box end: per known equilibrium, then elsewhere or not converged.

        Returns
        -------
        str
            One line: the box's half-width and the counts [-].
        """
        c, r = self.large.counts, self.roots
        return (f"box half-width {self.large.box:.4g}: {c[0]} starts reach theta_o = 0, {c[1]} reach {r[0]:.5f}, "
                f"{c[2]} reach {r[1]:.4f}, {self.large.elsewhere} elsewhere or not converged")


def basin_study(reduced, roots, x_tol: float, seed: int = 5, small: tuple = (0.1, 30),
                large: tuple = (0.4, 100)) -> BasinStudy:
    """Draw the starts of the small box, then those of the large one, from one generator.

    The half-width of a box is ``fraction * min(abs(roots))``; the order of the draws decides the numbers.

    Parameters
    ----------
    reduced : analysis.helicopter.hover_equilibrium.ReducedEquilibrium
        The square problem (:meth:`~analysis.helicopter.hover_equilibrium.ReducedEquilibrium.basin`).
    roots : array_like
        ``theta_o`` of the other equilibria [unstated units].
    x_tol : float
        How close counts as reaching an equilibrium [unstated units].
    seed : int
        The seed of ``numpy.random.default_rng``.
    small, large : (float, int)
        Each box's fraction of the nearest distance [-] and number of starts [-].

    Returns
    -------
    BasinStudy
        Both basins and the generator.
    """
    roots = np.asarray(roots)
    nearest = float(np.min(np.abs(roots)))
    rng = np.random.default_rng(seed)
    known = np.array([0.0, *roots])
    b_small = reduced.basin(rng, small[0] * nearest, small[1], known, x_tol)
    b_large = reduced.basin(rng, large[0] * nearest, large[1], known, x_tol)
    return BasinStudy(rng, roots, nearest, roots[np.argmin(np.abs(roots))], known, b_small, b_large)


@dataclass(frozen=True)
class EntryFindings:
    """What the printed entries of eq. (3.19) show: the disagreeing ones, entry (2,5) and entry (6,6).

    Attributes
    ----------
    bad : list of (str, str)
        The disagreeing entries' labels and check ids (:func:`analysis.helicopter.hover_entries.disagreeing_entries`).
    model_25, print_25 : float
        Entry (2,5), ``-w_c``, of the model and as printed [unstated].
    w_c : float
        The model's constant ``w_c`` [unstated].
    model_66, print_66 : float
        Entry (6,6), ``m_q(0)``, of the model and as printed [unstated].
    decimals_66 : int
        The decimals printed in entry (6,6) [-].
    passes_66 : bool
        Whether the printed (6,6) holds.
    """

    bad: list
    model_25: float
    print_25: float
    w_c: float
    model_66: float
    print_66: float
    decimals_66: int
    passes_66: bool

    @property
    def ratio_25(self) -> float:
        """``print_25 / w_c``: the printed entry in units of ``w_c`` [-]."""
        return self.print_25 / self.w_c


def entry_findings(model, Jx, status: Mapping) -> EntryFindings:
    """Collect entries (2,5) and (6,6) of the analytic Jacobian and the print, and the disagreeing entries.

    Parameters
    ----------
    model : analysis.helicopter.hover_case.HoverCaseModel
        The model (``A_printed``, ``w_c``).
    Jx : array_like
        The analytic ``df/dx`` at the operating point [unstated].
    status : mapping
        ``"A"`` and ``"B"`` -> boolean arrays (:func:`analysis.helicopter.hover_entries.log_printed_entries`).

    Returns
    -------
    EntryFindings
        The entries and the verdict of (6,6).
    """
    Jx = np.asarray(Jx)
    p66 = model.A_printed[5, 5]
    return EntryFindings(disagreeing_entries(status), Jx[1, 4], model.A_printed[1, 4], model.w_c, Jx[5, 5], p66,
                         printed_decimals(p66), bool(status["A"][5, 5]))


def claimed_rank(model, kind: str) -> tuple[int, str]:
    """The rank the text claims and its citation: ``published["<kind>_rank"]``, ``sources["<kind>_rank"]``.

    Parameters
    ----------
    model : analysis.helicopter.hover_case.HoverCaseModel
        The model.
    kind : {"controllability", "observability"}
        Which matrix.

    Returns
    -------
    rank : int
        The claimed rank [-].
    source : str
        Where the text claims it.
    """
    return int(model.published[f"{kind}_rank"].value), model.sources[f"{kind}_rank"]
