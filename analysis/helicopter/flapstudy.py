"""The rotor's flapping response to body rates at hover (eqs. 3.21-3.24) and the rate derivatives it predicts."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Sequence

from analysis.helicopter.derivatives import (BUILDUP, buildup as derivative_buildup, flapping_gains,
                                             hub_moment_per_tilt, rate_derivatives_from_flapping,
                                             rate_flapping_formulas)
from analysis.helicopter.linmodel import linearize_full
from analysis.helicopter.trim import level_flight, trim

__all__ = ["RATE_KEYS", "FLAP_EQUATIONS", "ROTATION_NAMES", "FlapStudy", "flap_study", "flap_studies"]

#: The derivatives the flapping study builds up, before the control powers.
RATE_KEYS = ["Mq", "Lp", "Mp", "Lq", "Nv", "Lv", "Mu", "Xu", "Zw", "Nr"]

#: The equation of Sect. 3.4 for each (flapping variable, body rate) gain, in the order the chapter shows them.
FLAP_EQUATIONS = {("a1", "q"): "(3.21)", ("b1", "p"): "(3.22)", ("b1", "q"): "(3.23)", ("a1", "p"): "(3.24)"}

#: The name of each rotation direction (+1, -1, seen from above).
ROTATION_NAMES = {1.0: "counter-clockwise", -1.0: "clockwise"}


@dataclass
class FlapStudy:
    """The flapping study of one rotation direction at hover.

    Attributes
    ----------
    trim : analysis.helicopter.trim.TrimResult
        The hover trim.
    gains : dict
        Quasi-static tip-path-plane tilt per body rate from the full linear model, ``(flap, rate) -> [s]``.
    formula : dict
        The same from eqs. (3.21)-(3.24) as read [s].
    rb : dict
        Derivative build-up, ``"main rotor alone"`` and ``"complete"`` -> key -> value [SI].
    k_tilt : float
        Hub moment per disc tilt, spring plus tilted thrust [N m/rad].
    pred : dict
        Rate derivatives predicted from the flapping response [SI].
    """

    trim: object
    gains: dict
    formula: dict
    rb: dict
    k_tilt: float
    pred: dict


def flap_study(heli, rotation: float, control_keys: Sequence[str] = (), hover_trim=None) -> FlapStudy:
    """Flapping gains, their formulas and the derivatives they predict, for one rotation direction at hover.

    Parameters
    ----------
    heli : analysis.helicopter.xcell.Helicopter
        The helicopter; its ``rotation`` is replaced by ``rotation``.
    rotation : float
        +1 counter-clockwise, -1 clockwise seen from above [-].
    control_keys : sequence of str
        Control derivatives added to the build-up (e.g. ``"M_theta_1s"``).
    hover_trim : analysis.helicopter.trim.TrimResult, optional
        A hover trim of the helicopter with that rotation, reused instead of trimming again.

    Returns
    -------
    FlapStudy
        The study.
    """
    h = heli.with_params(rotation=rotation)
    P = h.params
    t = hover_trim if hover_trim is not None else trim(level_flight(0.0), h)
    gains = flapping_gains(linearize_full(t, h), ("q", "p"))
    formula = rate_flapping_formulas(P.gamma_fb, P.Omega_nom, rotation)
    rb = derivative_buildup(t, h, {"main rotor alone": BUILDUP["main rotor alone"], "complete": {}},
                            RATE_KEYS + list(control_keys))
    k_tilt = hub_moment_per_tilt(P.K_beta, t.outputs["T_mr"], P.h_mr)
    return FlapStudy(trim=t, gains=gains, formula=formula, rb=rb, k_tilt=k_tilt,
                     pred=rate_derivatives_from_flapping(gains, k_tilt))


def flap_studies(heli, control_keys: Sequence[str] = (), hover_trim=None) -> dict:
    """:func:`flap_study` for the helicopter's own rotation and for the reverse one, in that order.

    Parameters
    ----------
    heli : analysis.helicopter.xcell.Helicopter
        The helicopter (``params.rotation``, +1 or -1 [-]).
    control_keys : sequence of str
        Control derivatives added to the build-up.
    hover_trim : analysis.helicopter.trim.TrimResult, optional
        The helicopter's hover trim, reused for its own rotation.

    Returns
    -------
    dict
        Rotation [-] -> :class:`FlapStudy`.
    """
    r = heli.params.rotation
    return {rot: flap_study(heli, rot, control_keys, hover_trim=hover_trim if rot == r else None) for rot in (r, -r)}
