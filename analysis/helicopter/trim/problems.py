"""Trim problems declared as data: the flight conditions of Table 3.1 and their variants (Sect. 3.2).

References
----------
.. [1] "Stability Analysis for Rotary-Wing Aircraft", Chapter 3 of the source textbook, Sect. 3.2 (trim: the steps
   of the numerical trim and the trim conditions of Table 3.1).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import Callable

from analysis.base.units import G0, KNOT
from analysis.io import DataError, load_toml

__all__ = ["FlightCondition", "TrimVariable", "TrimProblem", "FLIGHT_PATH_VARIABLES", "CONDITION_VARIABLES",
           "level_flight", "climb_descent", "autorotation", "autorotation_free_rotor", "coordinated_turn",
           "coordinated_turn_bank", "longitudinal_static_stability", "lateral_static_stability", "TABLE_3_1",
           "VARIANTS", "table_3_1_published", "knots", "KNOT"]


#: Trim variables that are not model states or inputs but set the flight path [rad].
FLIGHT_PATH_VARIABLES = ("gamma_v", "gamma_h")

#: Every trim variable that overrides a value of the :class:`FlightCondition` rather than a model state or input:
#: the flight-path angles [rad], the turn rate [rad/s] (bank-angle turn) and the airspeed [m/s] (free-rotor
#: autorotation at a prescribed descent angle).
CONDITION_VARIABLES = FLIGHT_PATH_VARIABLES + ("turn_rate", "V")

def knots(v_mps: float) -> float:
    """Speed in knots from [m/s].

    Parameters
    ----------
    v_mps : float
        Speed [m/s].

    Returns
    -------
    float
        The same speed [kt].
    """
    return v_mps / KNOT


@dataclass(frozen=True)
class FlightCondition:
    """The flight condition of a trim (step 1 of Sect. 3.2).

    Attributes
    ----------
    V : float
        Airspeed (no wind) [m/s].
    gamma_v : float
        Vertical flight-path angle, climb positive [rad] (a trim variable overrides it).
    gamma_h : float
        Horizontal flight-path angle: track minus heading, i.e. sideslip of the flight path [rad].
    turn_rate : float
        Rate of turn psi_dot [rad/s]; the body rates p, q, r follow from it and the attitude.
    engine_on : bool
        False for autorotation (no engine torque).
    fixed : tuple of (name, value)
        States or inputs held at given values, e.g. ``(("theta_c", 0.1),)`` [their units].
    """

    V: float = 0.0
    gamma_v: float = 0.0
    gamma_h: float = 0.0
    turn_rate: float = 0.0
    engine_on: bool = True
    fixed: tuple = ()

    def __post_init__(self):
        for name in ("V", "gamma_v", "gamma_h", "turn_rate"):
            val = getattr(self, name)
            if not isinstance(val, (int, float)) or not math.isfinite(val):
                raise ValueError(f"FlightCondition.{name} must be a finite number, got {val!r}")


@dataclass(frozen=True)
class TrimVariable:
    """A trim variable with its perturbation step (step 3) and default initial guess (step 4).

    Attributes
    ----------
    name : str
        A model input (``theta_c``), a model state (``phi``, ``theta``, ``Omega``) or a flight-path angle
        (``gamma_v``, ``gamma_h``).
    step : float
        Perturbation dh for the Jacobian, eq. (3.2) [unit of the variable].
    guess : float
        Default initial value [unit of the variable].
    """

    name: str
    step: float = 1e-7
    guess: float = 0.0


@dataclass(frozen=True)
class TrimProblem:
    """A trim problem as data: flight condition, trim variables, trim targets, tolerance (steps 1-3).

    The model adds its rotor-state closure (:meth:`analysis.helicopter.xcell.Helicopter.closure`): flapping states with
    their derivatives, and with the engine on the governor integral with the rotor-speed derivative, so that
    the whole state is steady, not only the targets of Table 3.1.

    Attributes
    ----------
    name : str
        Short name (``level``).
    row : str
        The Table 3.1 row this problem implements.
    condition : FlightCondition
        Airspeed, flight-path angles, turn rate, engine and fixed values.
    variables : tuple of TrimVariable
        In the order of Table 3.1.
    targets : tuple of str
        State derivatives driven to zero, as ``<state>_dot`` (``u_dot``, ``Omega_dot``).
    tol : float
        Convergence when the 2-norm of the target residual is below it [mixed units: m/s^2, rad/s^2].
    max_iter : int
        Maximum number of updates, eq. (3.3).
    """

    name: str
    row: str
    condition: FlightCondition
    variables: tuple
    targets: tuple
    tol: float = 1e-9
    max_iter: int = 40

    def at(self, **condition_changes) -> "TrimProblem":
        """The same problem at another flight condition, e.g. ``problem.at(V=10.0)``.

        Parameters
        ----------
        **condition_changes : float or bool or tuple
            Fields of :class:`FlightCondition` and their new values (``V`` [m/s], ``gamma_v`` [rad] ...).

        Returns
        -------
        TrimProblem
            A copy with the changed condition (variables, targets and tolerance unchanged).
        """
        return replace(self, condition=replace(self.condition, **condition_changes))

    @property
    def variable_names(self) -> list[str]:
        return [v.name for v in self.variables]


def level_flight(V: float = 0.0, *, tol: float = 1e-9) -> TrimProblem:
    """Table 3.1, row 1, "steady level flight or hover": variables theta_c, theta_1c, theta_1s, theta_cr, phi,
    theta; targets u', v', w', p', q', r'.

    Parameters
    ----------
    V : float
        Airspeed [m/s].
    tol : float
        Residual tolerance [m/s^2, rad/s^2].

    Returns
    -------
    TrimProblem
        The declaration (name ``level``).
    """
    return TrimProblem(
        name="level",
        row="Steady level flight or hover",
        condition=FlightCondition(V=V),
        variables=(TrimVariable("theta_c", 1e-7, 0.1), TrimVariable("theta_1c", 1e-7, 0.0),
                   TrimVariable("theta_1s", 1e-7, 0.0), TrimVariable("theta_cr", 1e-7, 0.1),
                   TrimVariable("phi", 1e-7, 0.0), TrimVariable("theta", 1e-7, 0.0)),
        targets=("u_dot", "v_dot", "w_dot", "p_dot", "q_dot", "r_dot"),
        tol=tol,
    )


def _attitude_controls(step: float = 1e-7) -> tuple:
    """The five variables shared by every row: lateral and longitudinal cyclic, tail rotor collective, attitudes."""
    return (TrimVariable("theta_1c", step, 0.0), TrimVariable("theta_1s", step, 0.0),
            TrimVariable("theta_cr", step, 0.1), TrimVariable("phi", step, 0.0), TrimVariable("theta", step, 0.0))


_RIGID_TARGETS = ("u_dot", "v_dot", "w_dot", "p_dot", "q_dot", "r_dot")


def climb_descent(V: float = 10.0, theta_c: float = 0.1, *, tol: float = 1e-9) -> TrimProblem:
    """Table 3.1, row 2, "climb or descent": the collective is set to a predefined value and the vertical
    flight-path angle gamma_v is found; variables theta_1c, theta_1s, theta_cr, phi, theta, gamma_v; targets
    u', v', w', p', q', r'.

    Parameters
    ----------
    V : float
        Airspeed along the flight path [m/s]; must be > 0 (at V = 0 gamma_v has no effect and the Jacobian is
        singular).
    theta_c : float
        The predefined collective [rad]: above the level-flight value the trim climbs, below it descends.
    tol : float
        Residual tolerance [m/s^2, rad/s^2].

    Returns
    -------
    TrimProblem
        The declaration (name ``climb``).
    """
    return TrimProblem(
        name="climb", row="Climb or descent",
        condition=FlightCondition(V=V, fixed=(("theta_c", float(theta_c)),)),
        variables=_attitude_controls() + (TrimVariable("gamma_v", 1e-7, 0.0),),
        targets=_RIGID_TARGETS, tol=tol,
    )


def autorotation(V: float = 10.0, *, gamma_v_guess: float = -0.4, tol: float = 1e-9) -> TrimProblem:
    """Table 3.1, row 3, "autorotation": no engine torque; variables theta_c, theta_1c, theta_1s, theta_cr, phi,
    theta, gamma_v; targets u', v', w', p', q', r' and the rotor-speed derivative Omega'.

    The rotor speed is held at the model's nominal value (it is not a trim variable): the collective that makes
    the net rotor torque zero at that speed is part of the solution, and gamma_v is the steady descent angle.

    Parameters
    ----------
    V : float
        Airspeed along the flight path [m/s], > 0.
    gamma_v_guess : float
        Initial guess of the flight-path angle [rad] (negative: descent).
    tol : float
        Residual tolerance [m/s^2, rad/s^2].

    Returns
    -------
    TrimProblem
        The declaration (name ``autorotation``, engine off).
    """
    return TrimProblem(
        name="autorotation", row="Autorotation",
        condition=FlightCondition(V=V, engine_on=False),
        variables=(TrimVariable("theta_c", 1e-7, 0.0),) + _attitude_controls()
        + (TrimVariable("gamma_v", 1e-7, gamma_v_guess),),
        targets=_RIGID_TARGETS + ("Omega_dot",), tol=tol,
    )


def coordinated_turn(V: float = 10.0, turn_rate: float = 0.2, *, tol: float = 1e-9) -> TrimProblem:
    """Table 3.1, row 4, "coordinated turn": a level turn at the given rate psi' with the velocity in the plane of
    the heading (gamma_h = 0); variables theta_c, theta_1c, theta_1s, theta_cr, phi, theta; targets
    u', v', w', p', q', r'. The body rates p, q, r follow from psi' and the attitude (see :func:`assemble`).

    Parameters
    ----------
    V : float
        Airspeed [m/s].
    turn_rate : float
        psi' [rad/s], positive turning to starboard.
    tol : float
        Residual tolerance [m/s^2, rad/s^2].

    Returns
    -------
    TrimProblem
        The declaration (name ``turn``).
    """
    return TrimProblem(
        name="turn", row="Coordinated turn",
        condition=FlightCondition(V=V, turn_rate=turn_rate),
        variables=(TrimVariable("theta_c", 1e-7, 0.1),) + _attitude_controls(),
        targets=_RIGID_TARGETS, tol=tol,
    )


def coordinated_turn_bank(V: float = 10.0, phi: float = 0.4, *, turn_rate_guess: float | None = None,
                          tol: float = 1e-9) -> TrimProblem:
    """Coordinated turn given by its bank angle (a turn is defined by its rate or, equally, its bank), a variant of
    Table 3.1 row 4 (in :data:`VARIANTS`, not in :data:`TABLE_3_1`): the roll attitude phi is prescribed and the
    turn rate psi' is found; variables theta_c, theta_1c, theta_1s, theta_cr, psi' (``turn_rate``, in phi's
    place), theta; targets u', v', w', p', q', r'; level (gamma_v = 0) with gamma_h = 0 as in
    :func:`coordinated_turn`.

    At the bank angle that :func:`coordinated_turn` finds for a turn rate, this declaration returns that rate.

    Parameters
    ----------
    V : float
        Airspeed [m/s], > 0 (at V = 0 a turn needs no bank: psi' does not enter the force balance and the
        Jacobian is singular).
    phi : float
        Prescribed Euler roll angle [rad], positive to starboard. The wings-level trim of a single-rotor
        helicopter is already rolled (tail rotor side force), so tan(phi) = V psi'/g holds approximately for
        phi minus that roll.
    turn_rate_guess : float, optional
        Initial guess of psi' [rad/s]; default the level-turn estimate G0 tan(phi)/V (standard gravity).
    tol : float
        Residual tolerance [m/s^2, rad/s^2].

    Returns
    -------
    TrimProblem
        The declaration (name ``turn_bank``; phi fixed, ``turn_rate`` a trim variable).

    Raises
    ------
    ValueError
        When V is not a finite airspeed > 0 or phi is not finite with ``|phi| < pi/2``.
    """
    if not (isinstance(V, (int, float)) and math.isfinite(V) and V > 0):
        raise ValueError(f"coordinated_turn_bank: V must be a finite airspeed > 0 m/s, got {V!r}")
    if not (isinstance(phi, (int, float)) and math.isfinite(phi) and abs(phi) < math.pi / 2):
        raise ValueError(f"coordinated_turn_bank: phi must be finite with |phi| < pi/2 rad, got {phi!r}")
    guess = G0 * math.tan(phi) / V if turn_rate_guess is None else float(turn_rate_guess)
    return TrimProblem(
        name="turn_bank", row="Coordinated turn, bank angle given",
        condition=FlightCondition(V=V, fixed=(("phi", float(phi)),)),
        variables=(TrimVariable("theta_c", 1e-7, 0.1), TrimVariable("theta_1c", 1e-7, 0.0),
                   TrimVariable("theta_1s", 1e-7, 0.0), TrimVariable("theta_cr", 1e-7, 0.1),
                   TrimVariable("turn_rate", 1e-7, guess), TrimVariable("theta", 1e-7, 0.0)),
        targets=_RIGID_TARGETS, tol=tol,
    )


def autorotation_free_rotor(gamma_v: float = -1.15, theta_c: float = -0.104, *, V_guess: float = 15.0,
                            Omega_guess: float = 167.0, tol: float = 1e-9) -> TrimProblem:
    """Autorotation with a free rotor speed, a variant of Table 3.1 row 3 (in :data:`VARIANTS`, not in
    :data:`TABLE_3_1`): no engine torque, the descent angle gamma_v and the collective prescribed, the rotor speed
    Omega at which the rotor settles found; variables theta_1c, theta_1s, theta_cr, phi, theta, Omega, V; targets
    u', v', w', p', q', r', Omega'.

    Counting: the published row holds Omega and finds theta_c and gamma_v. Holding the collective and prescribing
    gamma_v removes two variables and frees one (Omega), so a square problem needs one more: the airspeed along
    the path V is found too. The question answered is "on this glide angle, with the collective here, how fast
    does the helicopter fly and at what speed does the rotor settle". At the gamma_v and collective of a
    nominal-speed :func:`autorotation` trim it returns that trim's V and Omega_nom.

    Parameters
    ----------
    gamma_v : float
        Prescribed flight-path angle [rad], < 0 (descent). Default: about the X-Cell 60's autorotation at 15 m/s.
    theta_c : float
        The held collective [rad]. Default: about the X-Cell 60's at that autorotation.
    V_guess : float
        Initial guess of the airspeed along the path [m/s].
    Omega_guess : float
        Initial guess of the rotor speed [rad/s] (default: the X-Cell 60's nominal speed).
    tol : float
        Residual tolerance [m/s^2, rad/s^2].

    Returns
    -------
    TrimProblem
        The declaration (name ``autorotation_free_rotor``; engine off, collective fixed, Omega and V trim
        variables).

    Raises
    ------
    ValueError
        When an argument is not finite or gamma_v is not negative.
    """
    for name, val in (("gamma_v", gamma_v), ("theta_c", theta_c), ("V_guess", V_guess), ("Omega_guess", Omega_guess)):
        if not (isinstance(val, (int, float)) and math.isfinite(val)):
            raise ValueError(f"autorotation_free_rotor: {name} must be a finite number, got {val!r}")
    if not gamma_v < 0:
        raise ValueError(f"autorotation_free_rotor: gamma_v must be < 0 rad (a descent), got {gamma_v!r}")
    return TrimProblem(
        name="autorotation_free_rotor", row="Autorotation, free rotor speed",
        condition=FlightCondition(V=float(V_guess), gamma_v=float(gamma_v), engine_on=False,
                                  fixed=(("theta_c", float(theta_c)),)),
        variables=_attitude_controls() + (TrimVariable("Omega", 1e-6, float(Omega_guess)),
                                          TrimVariable("V", 1e-7, float(V_guess))),
        targets=_RIGID_TARGETS + ("Omega_dot",), tol=tol,
    )


def longitudinal_static_stability(V: float = 10.0, theta_c: float = 0.1, *, tol: float = 1e-9) -> TrimProblem:
    """Table 3.1, row 5, "longitudinal static stability": the collective held at a reference value while the speed
    is varied around the reference; variables theta_1c, theta_1s, theta_cr, phi, theta, gamma_v; targets
    u', v', w', p', q', r'. The same declaration as :func:`climb_descent`; the row differs in what is varied.

    Parameters
    ----------
    V : float
        Airspeed along the flight path [m/s], > 0.
    theta_c : float
        The held (reference) collective [rad].
    tol : float
        Residual tolerance [m/s^2, rad/s^2].

    Returns
    -------
    TrimProblem
        The declaration (name ``longitudinal``).
    """
    return replace(climb_descent(V, theta_c, tol=tol), name="longitudinal", row="Longitudinal static stability")


def lateral_static_stability(V: float = 10.0, gamma_h: float = 0.0, theta_c: float = 0.1, *,
                             as_published: bool = False, tol: float = 1e-9) -> TrimProblem:
    """Table 3.1, row 6, "lateral static stability": collective held, the sideslip of the flight path gamma_h
    prescribed and varied; variables theta_1c, theta_1s, theta_cr, phi, theta, gamma_v; targets
    u', v', w', p', q', r'.

    The published row lists gamma_h itself among the variables. Read literally (collective held, gamma_v = 0,
    gamma_h found) the problem is square but has nothing left to vary: at the reference collective it returns
    the reference level trim, gamma_h = 0 (the trim chapter shows this). To vary the sideslip, this declaration
    prescribes gamma_h and lets gamma_v take up the vertical balance, as the longitudinal row does;
    ``as_published=True`` gives the literal reading for comparison.

    Parameters
    ----------
    V : float
        Airspeed [m/s], > 0.
    gamma_h : float
        Track minus heading [rad] (positive: the helicopter moves to starboard of its nose, v > 0). With
        ``as_published`` it is the initial guess.
    theta_c : float
        The held collective [rad].
    as_published : bool
        True: the literal reading of the row (gamma_h found, gamma_v = 0).
    tol : float
        Residual tolerance [m/s^2, rad/s^2].

    Returns
    -------
    TrimProblem
        The declaration (name ``lateral``, or ``lateral_published`` with ``as_published``).
    """
    last = TrimVariable("gamma_h", 1e-7, gamma_h) if as_published else TrimVariable("gamma_v", 1e-7, 0.0)
    cond = FlightCondition(V=V, gamma_h=0.0 if as_published else gamma_h, fixed=(("theta_c", float(theta_c)),))
    return TrimProblem(name="lateral_published" if as_published else "lateral", row="Lateral static stability",
                       condition=cond, variables=_attitude_controls() + (last,), targets=_RIGID_TARGETS, tol=tol)


#: Declared trim problems by Table 3.1 row, in the table's order (factories with the airspeed [m/s] first; every
#: other argument has a default, so ``TABLE_3_1[name]()`` is a declaration).
TABLE_3_1: dict[str, Callable[..., TrimProblem]] = {
    "level": level_flight,
    "climb": climb_descent,
    "autorotation": autorotation,
    "turn": coordinated_turn,
    "longitudinal": longitudinal_static_stability,
    "lateral": lateral_static_stability,
}

#: Variants of Table 3.1 rows that the published table does not list (the same condition posed another way; not part of
#: :data:`TABLE_3_1`): name -> (the :data:`TABLE_3_1` row it varies, factory). Every argument has a default, so
#: ``VARIANTS[name][1]()`` is a declaration.
VARIANTS: dict[str, tuple[str, Callable[..., TrimProblem]]] = {
    "turn_bank": ("turn", coordinated_turn_bank),
    "autorotation_free_rotor": ("autorotation", autorotation_free_rotor),
}


def table_3_1_published() -> dict[str, dict]:
    """Table 3.1 as published, in our reading of the PDF extraction, from ``analysis/data/table_3_1.toml``.

    Returns
    -------
    dict
        Per row key (the keys of :data:`TABLE_3_1`, in the published order): ``row`` (its title), ``variables`` and
        ``targets`` (tuples of the code's names) and ``printed`` (what the extraction shows).

    Raises
    ------
    DataError
        When a row lacks a field or names a target that is not a state derivative.
    """
    data = load_toml("table_3_1")
    file = data["__file__"]
    rigid = tuple(data.get("rigid_targets", ()))
    if rigid != _RIGID_TARGETS:
        raise DataError(f"{file}: field 'rigid_targets' must be {list(_RIGID_TARGETS)}, got {list(rigid)}")
    out = {}
    for key, row in data.get("rows", {}).items():
        missing = {"row", "variables", "extra_targets", "printed"} - set(row)
        if missing:
            raise DataError(f"{file}: field 'rows.{key}' lacks {sorted(missing)}")
        bad = [t for t in row["extra_targets"] if not t.endswith("_dot")]
        if bad:
            raise DataError(f"{file}: field 'rows.{key}.extra_targets' must name state derivatives, got {bad}")
        out[key] = {"row": row["row"], "variables": tuple(row["variables"]),
                    "targets": rigid + tuple(row["extra_targets"]), "printed": row["printed"]}
    return out


