"""Trim problems declared as data (Table 3.1) and their solution (Sect. 3.2): Newton, chord, Broyden or Gauss-Newton."""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from typing import Callable, Sequence

import numpy as np

from .data import DataError, load_toml
from .linearize import jacobian
from .newton import ConvergenceError, SolveResult, solve
from .units import G0

__all__ = [
    "FlightCondition", "TrimVariable", "TrimProblem", "TrimResult", "TrimError", "Continuation",
    "FLIGHT_PATH_VARIABLES", "CONDITION_VARIABLES", "level_flight", "climb_descent", "autorotation",
    "autorotation_free_rotor", "coordinated_turn", "coordinated_turn_bank", "longitudinal_static_stability",
    "lateral_static_stability", "TABLE_3_1", "VARIANTS", "table_3_1_published", "declaration",
    "residual_function", "assemble", "trim", "trim_scipy", "trim_sequence", "continuation", "earth_from_body",
    "knots", "KNOT", "jacobian_null_direction",
]

#: Trim variables that are not model states or inputs but set the flight path [rad].
FLIGHT_PATH_VARIABLES = ("gamma_v", "gamma_h")

#: Every trim variable that overrides a value of the :class:`FlightCondition` rather than a model state or input:
#: the flight-path angles [rad], the turn rate [rad/s] (bank-angle turn) and the airspeed [m/s] (free-rotor
#: autorotation at a prescribed descent angle).
CONDITION_VARIABLES = FLIGHT_PATH_VARIABLES + ("turn_rate", "V")

#: One knot [m/s].
KNOT = 1852.0 / 3600.0


def knots(v_mps: float) -> float:
    """Speed in knots from [m/s]."""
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

    The model adds its rotor-state closure (:meth:`analysis.xcell.Helicopter.closure`): flapping states with
    their derivatives, and with the engine on the governor integral with the rotor-speed derivative, so that
    the whole state is steady, not only the targets of Table 3.1.

    Attributes
    ----------
    name : str
        Short name (``level``).
    row : str
        The Table 3.1 row this problem implements.
    condition : FlightCondition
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
        """The same problem at another flight condition, e.g. ``problem.at(V=10.0)``."""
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


def declaration(problem: TrimProblem, model=None) -> dict:
    """What a declared problem sets, finds and drives to zero, for the report's version of Table 3.1.

    Returns
    -------
    dict
        ``variables`` and ``targets`` (the problem's own, in order), ``prescribed`` (the flight condition and the
        fixed values, as ``name = value`` strings [SI]), and with ``model`` the closure's ``closure_variables``
        and ``closure_targets``.
    """
    c = problem.condition
    names = set(problem.variable_names)
    pres = [] if "V" in names else [f"V = {c.V:g} m/s"]
    for k in ("gamma_v", "gamma_h"):
        if k not in names:
            pres.append(f"{k} = {getattr(c, k):g} rad")
    if "turn_rate" not in names:
        pres.append(f"turn rate = {c.turn_rate:g} rad/s")
    pres += [f"{k} = {v:g}" for k, v in c.fixed]
    if not c.engine_on:
        pres.append("engine off")
    out = {"variables": list(problem.variable_names), "targets": list(problem.targets), "prescribed": pres}
    if model is not None:
        lay = _layout(problem, model)
        out["closure_variables"] = lay.names[lay.n_problem:]
        out["closure_targets"] = [t for t in lay.targets if t not in problem.targets]
        if not c.engine_on and "Omega" not in lay.names:
            out["prescribed"].append("Omega = its default (nominal) value")
    return out


def _body_from_earth(phi: float, theta: float, psi: float, vec) -> tuple[float, float, float]:
    """Earth-axes (north, east, down) vector expressed in body axes (3-2-1 Euler angles)."""
    sphi, cphi = math.sin(phi), math.cos(phi)
    sth, cth = math.sin(theta), math.cos(theta)
    sps, cps = math.sin(psi), math.cos(psi)
    x, y, z = vec
    bx = cth * cps * x + cth * sps * y - sth * z
    by = (sphi * sth * cps - cphi * sps) * x + (sphi * sth * sps + cphi * cps) * y + sphi * cth * z
    bz = (cphi * sth * cps + sphi * sps) * x + (cphi * sth * sps - sphi * cps) * y + cphi * cth * z
    return bx, by, bz


def earth_from_body(phi: float, theta: float, psi: float, vec) -> tuple[float, float, float]:
    """Body-axes vector expressed in earth axes (north, east, down), the inverse of the rotation used by
    :func:`assemble` (3-2-1 Euler angles) [unit of ``vec``]."""
    sphi, cphi = math.sin(phi), math.cos(phi)
    sth, cth = math.sin(theta), math.cos(theta)
    sps, cps = math.sin(psi), math.cos(psi)
    x, y, z = vec
    n = cth * cps * x + (sphi * sth * cps - cphi * sps) * y + (cphi * sth * cps + sphi * sps) * z
    e = cth * sps * x + (sphi * sth * sps + cphi * cps) * y + (cphi * sth * sps - sphi * cps) * z
    d = -sth * x + sphi * cth * y + cphi * cth * z
    return n, e, d


@dataclass
class _Layout:
    names: list          # all trim variables (problem's, then the closure's)
    steps: np.ndarray
    guess: np.ndarray
    targets: list        # all targets
    target_idx: list     # indices into the state derivative
    n_problem: int       # number of the problem's own variables


def _layout(problem: TrimProblem, model) -> _Layout:
    states, inputs = list(model.states), list(model.inputs)
    names = [v.name for v in problem.variables]
    steps = [v.step for v in problem.variables]
    guess = [v.guess for v in problem.variables]
    targets = list(problem.targets)
    for st, tg, h, g0 in model.closure(problem.condition.engine_on):
        if st not in names:
            names.append(st)
            steps.append(h)
            guess.append(g0)
        if tg not in targets:
            targets.append(tg)
    for n in names:
        if n not in states and n not in inputs and n not in CONDITION_VARIABLES:
            raise ValueError(f"trim problem {problem.name!r}: unknown trim variable {n!r}; expected a state "
                             f"{states}, an input {inputs} or one of {list(CONDITION_VARIABLES)}")
    idx = []
    for t in targets:
        base = t[:-4] if t.endswith("_dot") else None
        if base not in states:
            raise ValueError(f"trim problem {problem.name!r}: target {t!r} must be '<state>_dot' with a state of "
                             f"{states}")
        idx.append(states.index(base))
    if len(names) != len(targets):
        raise ValueError(f"trim problem {problem.name!r}: {len(names)} variables {names} but {len(targets)} "
                         f"targets {targets}; a Newton trim needs as many of each")
    return _Layout(names, np.array(steps, float), np.array(guess, float), targets, idx, len(problem.variables))


def assemble(problem: TrimProblem, model, values: Sequence[float], layout: _Layout | None = None):
    """State X and input U for given trim-variable values: attitude, flight path and turn rate fix u, v, w, p, q, r.

    A trim variable named in :data:`CONDITION_VARIABLES` (``gamma_v``, ``gamma_h``, ``turn_rate``, ``V``) overrides
    the flight condition's value.

    Parameters
    ----------
    problem : TrimProblem
    model : object
        Has ``states``, ``inputs``, ``default_state()``, ``closure(engine_on)``.
    values : sequence of float
        Trim variables in the order of the problem's variables followed by the closure's.

    Returns
    -------
    X, U : ndarray
    """
    lay = layout or _layout(problem, model)
    states, inputs = list(model.states), list(model.inputs)
    X = model.default_state()
    U = np.zeros(len(inputs))
    cond = problem.condition
    path = {"gamma_v": cond.gamma_v, "gamma_h": cond.gamma_h, "turn_rate": cond.turn_rate, "V": cond.V}
    for name, val in list(cond.fixed) + list(zip(lay.names, values)):
        if name in inputs:
            U[inputs.index(name)] = val
        elif name in states:
            X[states.index(name)] = val
        elif name in path:
            path[name] = val
        else:
            raise ValueError(f"unknown variable {name!r}")
    phi, theta, psi = X[states.index("phi")], X[states.index("theta")], X[states.index("psi")]
    V, gv, gh = path["V"], path["gamma_v"], path["gamma_h"]
    ve = (V * math.cos(gv) * math.cos(psi + gh), V * math.cos(gv) * math.sin(psi + gh), -V * math.sin(gv))
    X[states.index("u")], X[states.index("v")], X[states.index("w")] = _body_from_earth(phi, theta, psi, ve)
    pr = path["turn_rate"]
    X[states.index("p")] = -pr * math.sin(theta)
    X[states.index("q")] = pr * math.sin(phi) * math.cos(theta)
    X[states.index("r")] = pr * math.cos(phi) * math.cos(theta)
    return X, U


def residual_function(problem: TrimProblem, model):
    """The trim residual ``Y(values)`` (the targets, zero at trim) with the variable layout.

    Returns
    -------
    residual : callable
        ``residual(values) -> ndarray`` of the targets [m/s^2, rad/s^2, ...].
    names : list of str
        All trim variables (problem's then closure's).
    steps, guess : ndarray
        Perturbation steps and default initial guess.
    targets : list of str
    """
    lay = _layout(problem, model)
    residual = _residual(problem, model, lay)
    return residual, lay.names, lay.steps, lay.guess, lay.targets


def _residual(problem: TrimProblem, model, lay: _Layout):
    engine_on = problem.condition.engine_on
    idx = lay.target_idx

    def residual(values):
        X, U = assemble(problem, model, values, lay)
        xd = model.f(X, U, engine_on)
        return xd[idx]

    return residual


@dataclass
class TrimResult:
    """A converged trim. Unpacks like a tuple: ``X, U = result`` (the trimmed state and inputs).

    Attributes
    ----------
    problem : TrimProblem
    X, U : ndarray
        Trimmed state (model order) and inputs [SI].
    values : dict
        Trim-variable values by name [rad, rad/s, ...].
    names, targets : list of str
    residual : ndarray
        Target residual at the solution.
    converged : bool
    iterations : int
    history : list of dict
        Per iterate ``x``, ``residual_norm``, ``step_norm`` (initial guess first).
    jacobian : ndarray
        Last Jacobian (targets by variables) of the iteration.
    cond : float
        Its 2-norm condition number.
    n_evals : int
        Model evaluations in all.
    method : str
    outputs : dict
        The model's intermediate quantities at the trim (thrust, inflow, power, ...).
    """

    problem: TrimProblem
    X: np.ndarray
    U: np.ndarray
    values: dict
    names: list
    targets: list
    residual: np.ndarray
    converged: bool
    iterations: int
    history: list = field(repr=False)
    jacobian: np.ndarray = field(repr=False)
    cond: float
    n_evals: int
    method: str
    outputs: dict = field(repr=False, default_factory=dict)

    def __iter__(self):
        yield self.X
        yield self.U

    @property
    def residual_norms(self) -> np.ndarray:
        """Residual 2-norm per iterate, initial guess first."""
        return np.array([h["residual_norm"] for h in self.history])

    @property
    def x(self) -> np.ndarray:
        """Trim-variable vector in the order of ``names``."""
        return np.array([self.values[n] for n in self.names])

    @property
    def residual_norm(self) -> float:
        """2-norm of the target residual at the solution [m/s^2, rad/s^2]."""
        return float(np.linalg.norm(self.residual))

    @property
    def gamma_v(self) -> float:
        """Vertical flight-path angle of the trim, climb positive [rad] (the variable's value or the condition's)."""
        return self.values.get("gamma_v", self.problem.condition.gamma_v)

    @property
    def gamma_h(self) -> float:
        """Horizontal flight-path angle (track minus heading) of the trim [rad]."""
        return self.values.get("gamma_h", self.problem.condition.gamma_h)

    @property
    def V(self) -> float:
        """Airspeed along the flight path of the trim [m/s] (the variable's value or the condition's)."""
        return self.values.get("V", self.problem.condition.V)

    @property
    def turn_rate(self) -> float:
        """Rate of turn psi' of the trim [rad/s] (the variable's value or the condition's)."""
        return self.values.get("turn_rate", self.problem.condition.turn_rate)

    @property
    def climb_rate(self) -> float:
        """Rate of climb V sin(gamma_v) [m/s] (negative: descent)."""
        return self.V * math.sin(self.gamma_v)

    def value(self, name: str) -> float:
        """A trim variable, a fixed value of the condition, or a state or input of the trimmed point."""
        if name in self.values:
            return self.values[name]
        fixed = dict(self.problem.condition.fixed)
        if name in fixed:
            return float(fixed[name])
        if name in CONDITION_VARIABLES:
            return getattr(self, name)
        raise KeyError(f"{name!r} is neither a trim variable nor a fixed value of trim {self.problem.name!r}")


class TrimError(ConvergenceError):
    """A trim did not converge. ``.result`` is the solver's :class:`~analysis.newton.SolveResult` (history,
    Jacobian), ``.problem`` the trim problem."""

    def __init__(self, message: str, result: SolveResult | None, problem: TrimProblem):
        super().__init__(message, result)
        self.problem = problem


def _describe(problem: TrimProblem) -> str:
    c = problem.condition
    fixed = "".join(f", {k} = {v:.4g}" for k, v in c.fixed)
    free = [n for n in problem.variable_names if n in CONDITION_VARIABLES]
    found = f" (found, not prescribed: {', '.join(free)})" if free else ""
    return (f"trim {problem.name!r} at V = {c.V:.4g} m/s, gamma_v = {c.gamma_v:.4g} rad, gamma_h = "
            f"{c.gamma_h:.4g} rad, turn rate {c.turn_rate:.4g} rad/s, engine {'on' if c.engine_on else 'off'}"
            f"{fixed}{found}")


def _result(problem, model, sol_x, residual, converged, iterations, history, J, cond, n_evals, method, lay):
    X, U = assemble(problem, model, sol_x, lay)
    return TrimResult(problem=problem, X=X, U=U, values=dict(zip(lay.names, map(float, sol_x))),
                      names=list(lay.names), targets=list(lay.targets), residual=np.asarray(residual),
                      converged=converged, iterations=iterations, history=history, jacobian=J, cond=cond,
                      n_evals=n_evals, method=method,
                      outputs=model.outputs(X, U, problem.condition.engine_on))


def trim(problem: TrimProblem, model, method: str = "newton", x0=None, *, max_iter: int | None = None,
         jacobian0=None) -> TrimResult:
    """Trim ``model`` for ``problem`` by Newton (Jacobian every iteration), chord (Jacobian once), Broyden or
    Gauss-Newton, steps 4-10.

    Parameters
    ----------
    problem : TrimProblem
    model : object
        ``f(X, U, engine_on)``, ``states``, ``inputs``, ``default_state()``, ``closure(engine_on)``,
        ``outputs(X, U, engine_on)`` (e.g. :class:`analysis.xcell.Helicopter`).
    method : {"newton", "chord", "broyden", "gauss-newton"}
        The iteration of :func:`analysis.newton.solve`; ``broyden`` forms one Jacobian and updates it by rank-one
        corrections (fewest model evaluations).
    x0 : array_like or dict, optional
        Initial guess: a vector in the order of all trim variables, a dict by name (missing names take the default
        guess), or a previous :class:`TrimResult` (continuation). Default: the declared guesses.
    max_iter : int, optional
        Overrides ``problem.max_iter``.
    jacobian0 : array_like, optional
        A Jacobian of the residual (targets by variables) to start ``chord`` or ``broyden`` from instead of
        forming one, e.g. ``previous.jacobian`` along a continuation (see :func:`continuation`).

    Returns
    -------
    TrimResult

    Raises
    ------
    TrimError
        When the iteration does not converge, the Jacobian is singular or the model returns non-finite values;
        carries the iteration history.
    """
    lay = _layout(problem, model)
    residual, names, steps, guess = _residual(problem, model, lay), lay.names, lay.steps, lay.guess
    x_init = guess.copy()
    if isinstance(x0, TrimResult):
        x0 = x0.values
    if isinstance(x0, dict):
        for k, v in x0.items():
            if k in names:
                x_init[names.index(k)] = v
    elif x0 is not None:
        x_init = np.asarray(x0, dtype=float)
    try:
        sol = solve(residual, x_init, steps, method=method, tol=problem.tol,
                    max_iter=problem.max_iter if max_iter is None else max_iter, names=names, jacobian0=jacobian0)
    except ConvergenceError as exc:
        raise TrimError(f"{_describe(problem)} ({method}) failed: {exc}", exc.result, problem) from None
    return _result(problem, model, sol.x, sol.residual, sol.converged, sol.iterations, sol.history, sol.jacobian,
                   sol.cond, sol.n_evals, method, lay)


def trim_scipy(problem: TrimProblem, model, x0=None, *, method: str = "hybr") -> TrimResult:
    """The same trim solved by :func:`scipy.optimize.root` on the same residual (cross-check).

    Parameters
    ----------
    method : str
        scipy's root method (``hybr``: MINPACK's Powell hybrid with its own finite-difference Jacobian).

    Raises
    ------
    TrimError
        When scipy reports failure or the residual is above the problem's tolerance.
    """
    from scipy.optimize import root

    lay = _layout(problem, model)
    residual, names, steps, guess = _residual(problem, model, lay), lay.names, lay.steps, lay.guess
    x_init = guess.copy() if x0 is None else np.asarray(x0, dtype=float)
    history = []
    count = [0]

    def fun(x):
        count[0] += 1
        y = residual(x)
        history.append({"x": np.array(x, float), "residual_norm": float(np.linalg.norm(y)), "step_norm": np.nan})
        return y

    sol = root(fun, x_init, method=method, options={"xtol": 1e-13} if method == "hybr" else None)
    y = residual(sol.x)
    norm = float(np.linalg.norm(y))
    if not sol.success and norm >= problem.tol:
        raise TrimError(f"{_describe(problem)} (scipy {method}) failed: {sol.message}", None, problem)
    if norm >= problem.tol:
        raise TrimError(f"{_describe(problem)} (scipy {method}): residual {norm:.3g} above tol {problem.tol:g}",
                        None, problem)
    J = getattr(sol, "fjac", None)
    return _result(problem, model, sol.x, y, True, int(getattr(sol, "nit", 0) or 0), history,
                   np.full((len(names), len(names)), np.nan) if J is None else J, float("nan"), count[0] + 1,
                   f"scipy-{method}", lay)


def trim_sequence(problems: Sequence[TrimProblem], model, x0=None, method: str = "newton") -> list:
    """Trim a sequence of problems, each started from the previous solution (continuation in any parameter:
    collective, speed, sideslip, turn rate).

    Unlike :func:`continuation`, which records the first failure and stops (to locate the edge of an envelope),
    this raises: use it where every trim must converge (a chapter's build then stops).

    Parameters
    ----------
    problems : sequence of TrimProblem
        In the order to solve them; neighbours should be close.
    x0 : optional
        Initial guess of the first trim (as for :func:`trim`).

    Returns
    -------
    list of TrimResult

    Raises
    ------
    TrimError
        At the first problem that does not trim (its message names the problem and its condition).
    """
    out = []
    guess = x0
    for prob in problems:
        res = trim(prob, model, method=method, x0=guess)
        out.append(res)
        guess = res
    return out


@dataclass
class Continuation:
    """A sequence of trims, each started from the last.

    Attributes
    ----------
    speeds : ndarray
        Requested airspeeds [m/s].
    results : list of TrimResult
        Converged trims, in order (fewer than ``speeds`` if the sweep stopped).
    failure : TrimError or None
        The error at the first speed that did not trim.
    failed_speed : float or None
        That speed [m/s].
    """

    speeds: np.ndarray
    results: list
    failure: TrimError | None = None
    failed_speed: float | None = None

    @property
    def V(self) -> np.ndarray:
        """Speeds of the converged trims [m/s]."""
        return np.array([r.problem.condition.V for r in self.results])

    def value(self, name: str) -> np.ndarray:
        """A trim variable against speed."""
        return np.array([r.values[name] for r in self.results])

    def output(self, name: str) -> np.ndarray:
        """A model output against speed."""
        return np.array([r.outputs[name] for r in self.results])

    @property
    def n_evals(self) -> int:
        return sum(r.n_evals for r in self.results)


def continuation(problem: TrimProblem, model, speeds: Sequence[float], method: str = "newton",
                 x0=None, *, refine: int = 0, reuse_jacobian: bool = True,
                 predictor: str | None = None) -> Continuation:
    """Trim at each speed in turn, each started from the previous solution (Sect. 3.2's remedy for the initial
    guess); stops at the first failure and records it.

    Parameters
    ----------
    problem : TrimProblem
        Template; its condition's ``V`` is replaced by each speed [m/s].
    speeds : sequence of float
        Airspeeds [m/s], increasing.
    x0 : optional
        Initial guess of the first trim (as for :func:`trim`).
    refine : int
        After a failure, up to this many halvings of the speed step towards the failing speed (to locate the edge
        of the envelope); the refined trims are appended to ``results``.
    reuse_jacobian : bool
        With ``chord`` or ``broyden``, start each trim from the last Jacobian of the previous one (no Jacobian is
        formed by differences unless a step fails to reduce the residual).
    predictor : {None, "secant"}
        Initial guess of each trim: the previous solution (None), or its linear extrapolation in speed through the
        two previous solutions (``secant``; the first two trims start from the previous solution).
    """
    if predictor not in (None, "secant"):
        raise ValueError(f"predictor must be None or 'secant', got {predictor!r}")
    speeds = np.asarray(speeds, dtype=float)
    out = Continuation(speeds=speeds, results=[])
    guess = x0
    reuse = reuse_jacobian and method in ("chord", "broyden")
    for V in speeds:
        J0 = guess.jacobian if reuse and isinstance(guess, TrimResult) else None
        start = guess
        if predictor == "secant" and len(out.results) >= 2:
            r1, r2 = out.results[-1], out.results[-2]
            V1, V2 = r1.problem.condition.V, r2.problem.condition.V
            start = r1.x + (float(V) - V1) / (V1 - V2) * (r1.x - r2.x) if V1 != V2 else r1.x
        try:
            res = trim(problem.at(V=float(V)), model, method=method, x0=start, jacobian0=J0)
        except TrimError as exc:
            out.failure, out.failed_speed = exc, float(V)
            break
        out.results.append(res)
        guess = res
    if out.failure is not None and out.results and refine > 0:
        lo, hi = out.results[-1].problem.condition.V, out.failed_speed
        for _ in range(refine):
            mid = 0.5 * (lo + hi)
            try:
                res = trim(problem.at(V=mid), model, method=method, x0=out.results[-1])
            except TrimError as exc:
                hi, out.failure, out.failed_speed = mid, exc, mid
                continue
            out.results.append(res)
            lo = mid
    return out


def jacobian_null_direction(result: TrimResult, model, *, scheme: str = "central") -> dict:
    """Singular values of the trim Jacobian at a converged trim, and the directions of the smallest one.

    Near the edge of an envelope the Jacobian becomes singular; its right singular vector of the smallest
    singular value names the trim variables whose combination has lost its effect, the left one the targets that
    effect went to. The Jacobian is recomputed at ``result.x`` with the problem's declared steps (central
    differences by default: the forward-difference Jacobian of the last Newton iteration carries truncation and
    round-off noise of the size of a vanishing column).

    Parameters
    ----------
    result : TrimResult
        A converged trim.
    model : object
        The model it was trimmed with.
    scheme : {"central", "forward"}

    Returns
    -------
    dict
        ``singular_values`` (descending) [mixed units], ``cond`` [-], ``variables`` and ``targets``: the right and
        left singular vectors of the smallest singular value by name (unit 2-norm, sign such that the largest
        variable component is positive), ``jacobian`` (targets by variables).
    """
    residual, names, steps, _, targets = residual_function(result.problem, model)
    J, _ = jacobian(residual, result.x, steps, scheme=scheme)
    U, s, Vt = np.linalg.svd(J)
    v, u = Vt[-1], U[:, -1]
    sign = 1.0 if v[int(np.argmax(np.abs(v)))] >= 0 else -1.0
    return {"singular_values": s, "cond": float(s[0] / s[-1]) if s[-1] > 0 else float("inf"),
            "variables": dict(zip(names, map(float, sign * v))), "targets": dict(zip(targets, map(float, sign * u))),
            "jacobian": J}
