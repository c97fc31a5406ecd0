"""The linearization chapter's tables: perturbation steps, step study, inertia, derivatives, modes in a turn."""

from __future__ import annotations

from typing import Mapping, Sequence

__all__ = ["DEFAULT_STEP_COLUMNS", "default_step_rows", "STEP_COLUMNS", "step_rows", "INERTIA_COLUMNS",
           "inertia_rows", "derivative_columns", "derivative_rows", "TURN_MODE_COLUMNS", "turn_mode_rows",
           "PERTURBATION_COLUMNS", "RANK_COLUMNS", "PBH_COLUMNS"]

#: The step that balances truncation and round-off per scheme: the rule as text and its power of eps.
_RULES = {"forward": ("ε^(1/2)", 1 / 2), "central": ("ε^(1/3)", 1 / 3)}

#: Headers of :func:`default_step_rows`.
DEFAULT_STEP_COLUMNS = ["scheme", "h_rel [-]", "h_abs [unit of x_i]", "balance rule", "rule value [-]"]

#: Headers of :func:`step_rows`.
STEP_COLUMNS = ["condition", "scheme", "evaluations per [A B] [-]", "best step s [-]", "error at best [-]",
                "error at default step [-]"]

#: Headers of :func:`inertia_rows`.
INERTIA_COLUMNS = ["quantity", "value", "unit"]

#: Headers of the rows of ``analysis.helicopter.linstudies.PerturbationRemainder.rows``.
PERTURBATION_COLUMNS = ["V [m/s]", "perturbation size ε [SI]", "‖Δẋ − AΔx − BΔu‖ [SI units of ẋ]",
                        "‖Δẋ − AΔx − BΔu‖ / ‖Δẋ‖ [-]"]

#: Headers of the rows of ``analysis.helicopter.linstudies.RankTests.rows``.
RANK_COLUMNS = ["V [m/s]", "test", "numerical rank [-]", "σ_r / tol [-]", "PBH: every mode passes"]

#: Headers of the rows of ``analysis.helicopter.linstudies.RankTests.pbh_rows``.
PBH_COLUMNS = ["V [m/s]", "λ [1/s]", "rank [A−λI; C] [-]", "observable", "σ_8 / tol [-]"]

#: Headers of :func:`turn_mode_rows`.
TURN_MODE_COLUMNS = ["mode (level)", "mode (turn)", "level λ [1/s]", "turn λ [1/s]", "level ω_n [rad/s]",
                     "turn ω_n [rad/s]", "level ζ [-]", "turn ζ [-]", "dominant states in the turn"]

#: The difference schemes, in the order of the tables.
_SCHEMES = ("forward", "central")


def default_step_rows(defaults: Mapping, eps: float) -> list[list]:
    """The project's default perturbation steps per scheme, beside the step that balances truncation and round-off.

    The forward difference's error ``O(h) + O(eps/h)`` is smallest at ``h ~ eps^(1/2)``, the central difference's
    ``O(h^2) + O(eps/h)`` at ``h ~ eps^(1/3)``.

    Parameters
    ----------
    defaults : mapping
        ``analysis.numerics.linearize.DEFAULTS``: scheme -> ``rel_step`` [-] and ``abs_step`` [unit of x_i].
    eps : float
        The machine epsilon [-].

    Returns
    -------
    list of list
        Under :data:`DEFAULT_STEP_COLUMNS`, forward then central.
    """
    return [[s, defaults[s]["rel_step"], defaults[s]["abs_step"], _RULES[s][0], eps ** _RULES[s][1]]
            for s in _SCHEMES]


def step_rows(studies: Mapping, defaults: Mapping) -> list[list]:
    """Per condition and scheme: the evaluations, the best step and its error, and the error of the default step.

    Parameters
    ----------
    studies : mapping
        Condition (airspeed [m/s]) -> :class:`analysis.numerics.stepstudy.StepStudy`.
    defaults : mapping
        ``analysis.numerics.linearize.DEFAULTS`` (``rel_step`` [-] per scheme).

    Returns
    -------
    list of list
        Under :data:`STEP_COLUMNS`: ``"V = ... m/s"``, scheme, evaluations [-], best step [-], its error [-], error
        at the default step [-].
    """
    return [[f"V = {V:g} m/s", sch, study.n_evals[sch], *study.best(sch), study.error_at(sch, defaults[sch]["rel_step"])]
            for V, study in studies.items() for sch in _SCHEMES]


def inertia_rows(inertia, Izz_airframe: float, I_rot: float) -> list[list]:
    """The mass and inertias that normalise the rows of A and B.

    The 8-state model's yaw inertia is the airframe's plus the drive train's, ``I_zz + I_rot``, and
    ``Gamma = I_xx I_zz - I_xz^2``.

    Parameters
    ----------
    inertia : analysis.helicopter.dimensional.Inertia
        The model's mass [kg] and inertias [kg m²] (yaw inertia with the drive train), ``Gamma`` [kg² m⁴].
    Izz_airframe : float
        The airframe's yaw inertia [kg m²].
    I_rot : float
        The drive train's [kg m²].

    Returns
    -------
    list of list
        Under :data:`INERTIA_COLUMNS`.
    """
    return [["m", inertia.m, "kg"], ["Ixx", inertia.Ixx, "kg m²"], ["Iyy", inertia.Iyy, "kg m²"],
            ["Izz (airframe)", Izz_airframe, "kg m²"], ["I_rot (drive train)", I_rot, "kg m²"],
            ["Izz + I_rot (8-state model)", inertia.Izz, "kg m²"], ["Ixz", inertia.Ixz, "kg m²"],
            ["Γ = Ixx Izz − Ixz²", inertia.Gamma, "kg² m⁴"]]


def derivative_columns(conditions: Sequence[float]) -> list[str]:
    """Headers of :func:`derivative_rows`.

    Parameters
    ----------
    conditions : sequence of float
        The airspeeds of the columns [m/s].

    Returns
    -------
    list of str
        ``derivative``, ``unit`` and one ``V = ... m/s`` per condition.
    """
    return ["derivative", "unit", *[f"V = {V:g} m/s" for V in conditions]]


def derivative_rows(derivatives: Mapping, force_rows: Sequence) -> list[list]:
    """The dimensional derivatives of the force and moment rows per condition, those zero at every one left out.

    Parameters
    ----------
    derivatives : mapping
        Condition (airspeed [m/s]) -> :class:`analysis.helicopter.dimensional.Derivatives`; the first gives the
        names and units.
    force_rows : sequence
        Per state row, the force or moment it holds, ``None`` for a kinematic row
        (:data:`analysis.helicopter.dimensional.FORCE_ROWS`).

    Returns
    -------
    list of list
        Under :func:`derivative_columns`: name, unit, value per condition [unit].
    """
    ders = list(derivatives.values())
    out = []
    for nm, i, j, ctl in ders[0].names():
        if force_rows[i] is None:
            continue
        vals = [d[nm] for d in ders]
        if max(abs(v) for v in vals) == 0.0:
            continue
        out.append([nm, ders[0].unit(nm), *vals])
    return out


def turn_mode_rows(level, turn_of: Mapping[int, object]) -> list[list]:
    """Each mode of level flight beside the mode of the turn paired with it.

    Parameters
    ----------
    level : analysis.numerics.modes.ModeTable
        The modes in level flight.
    turn_of : mapping
        Index of a level-flight mode -> the turn's mode paired with it (by participation).

    Returns
    -------
    list of list
        Under :data:`TURN_MODE_COLUMNS`: names, eigenvalues [1/s], natural frequencies [rad/s], damping ratios [-],
        the turn mode's dominant states.
    """
    out = []
    for i, mo in enumerate(level):
        mt = turn_of[i]
        out.append([mo.name, mt.name, mo.eigenvalue, mt.eigenvalue, mo.wn, mt.wn, mo.zeta, mt.zeta,
                    ", ".join(mt.dominant())])
    return out
