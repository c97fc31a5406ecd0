"""The derivatives chapter's contributing sources as records: cyclic tilt, tail load, lateral shares, flybar lag."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Mapping, Sequence

from analysis.base.checks import CheckLog
from analysis.helicopter.derivatives import lag_time, model_normalised

__all__ = ["CyclicTilt", "cyclic_tilt", "log_mu_rotor_checks", "TailLoad", "tail_load", "LateralShares",
           "lateral_shares", "FlybarLag", "flybar_lag", "SignSummary", "sign_summary"]


@dataclass(frozen=True)
class CyclicTilt:
    """Force and moment of the longitudinal cyclic: a disc tilt gives them opposite signs.

    Attributes
    ----------
    X_d, M_d : float
        The R50's ``X_delta/m`` [ft/s^2 per unit] and ``M_delta/Iyy`` [1/s^2 per unit], entries (u, 1), (q, 1) of B.
    xcell : float
        The X-Cell's ``(X_theta_1s/m) / (M_theta_1s/Iyy)`` at hover [m].
    """

    X_d: float
    M_d: float
    xcell: float


def cyclic_tilt(r50, hover_derivs) -> CyclicTilt:
    """The R50's cyclic force and moment, ``B[u, 0]`` and ``B[q, 0]``, and the X-Cell's ratio of the two.

    The X-Cell's ratio is ``(X_theta_1s/m) / (M_theta_1s/Iyy)``
    (:func:`analysis.helicopter.derivatives.model_normalised`).

    Parameters
    ----------
    r50 : analysis.io.LinearModel
        The published R50 hover model (first input the longitudinal cyclic).
    hover_derivs : analysis.helicopter.dimensional.Derivatives
        The X-Cell's derivatives at hover [SI].

    Returns
    -------
    CyclicTilt
        Both R50 entries and the X-Cell's ratio [m].
    """
    iu, iq = r50.index("u"), r50.index("q")
    xs = model_normalised(hover_derivs, "X_theta_1s") / model_normalised(hover_derivs, "M_theta_1s")
    return CyclicTilt(float(r50.B[iu, 0]), float(r50.B[iq, 0]), xs)


def log_mu_rotor_checks(log: CheckLog, contrib: Mapping, conditions: Sequence[str]) -> None:
    """Log ``mu_rotor_<condition>``: the main rotor's ``Mu`` alone is positive (it flaps back in a head wind).

    Parameters
    ----------
    log : analysis.base.checks.CheckLog
        The chapter's checks.
    contrib : mapping
        Condition -> contribution -> key -> value (:class:`analysis.helicopter.derivstudies.ComponentBuildup`)
        [SI].
    conditions : sequence of str
        The conditions, in the order checked.
    """
    for c in conditions:
        log.property(f"mu_rotor_{c}", f"Mu of the main rotor alone, {c} [N s]", contrib[c]["main rotor"]["Mu"],
                     contrib[c]["main rotor"]["Mu"] > 0, "> 0 (rotor flaps back in a head wind)",
                     source="Sect. 3.4, Mu bullet", unit="N s")


@dataclass(frozen=True)
class TailLoad:
    """The horizontal tail's load at a trim and its contribution to ``Mu``.

    Attributes
    ----------
    Z_ht : float
        The tail's force, positive down [N].
    mu : float
        The tail's contribution to ``Mu`` [N s].
    """

    Z_ht: float
    mu: float

    @property
    def load(self) -> str:
        """``"download"`` when ``Z_ht > 0``, else ``"upload"``."""
        return "download" if self.Z_ht > 0 else "upload"

    @property
    def holds(self) -> bool:
        """``mu > 0`` under a download, ``mu < 0`` under an upload."""
        return (self.mu > 0) if self.Z_ht > 0 else (self.mu < 0)


def tail_load(trim_result, contrib: Mapping) -> TailLoad:
    """The tail force ``Z_ht`` of a trim and the tail's ``Mu`` contribution at it.

    Parameters
    ----------
    trim_result : analysis.helicopter.trim.TrimResult
        The trim (``outputs["Z_ht"]``, positive down) [N].
    contrib : mapping
        Contribution -> key -> value at that trim [SI].

    Returns
    -------
    TailLoad
        The force [N] and the contribution [N s].
    """
    return TailLoad(trim_result.outputs["Z_ht"], contrib["horizontal tail"]["Mu"])


@dataclass(frozen=True)
class LateralShares:
    """Shares of the weathercock stability ``Nv`` from the tail rotor and the fin.

    Attributes
    ----------
    tail_and_fin : float
        ``(Nv_tail rotor + Nv_fin) / Nv`` in forward flight [-].
    fin_hover, fin_forward : float
        ``Nv_fin / Nv`` at hover and in forward flight [-].
    nv_forward : float
        ``Nv`` of the complete helicopter in forward flight [N s].
    """

    tail_and_fin: float
    fin_hover: float
    fin_forward: float
    nv_forward: float


def lateral_shares(build) -> LateralShares:
    """The shares of ``Nv`` (:meth:`analysis.helicopter.derivstudies.ComponentBuildup.share`).

    Parameters
    ----------
    build : analysis.helicopter.derivstudies.ComponentBuildup
        The build-up at ``"hover"`` and ``"forward"``.

    Returns
    -------
    LateralShares
        The shares [-] and the forward ``Nv`` [N s].
    """
    return LateralShares(build.share("forward", ["tail rotor", "vertical fin"], "Nv"),
                         build.share("hover", ["vertical fin"], "Nv"), build.share("forward", ["vertical fin"], "Nv"),
                         build.tables["forward"]["complete"]["Nv"])


@dataclass(frozen=True)
class FlybarLag:
    """The rotor's lag behind a constant pitch rate: the model's against ``16/(gamma Omega)``.

    Attributes
    ----------
    model : float
        ``-a1/q`` of the model's flapping response [s].
    flybar, blade : float
        ``16/(gamma Omega)`` with the flybar's and with the blades' Lock number [s].
    cross : float
        ``abs(a1/p) / model``: the cross term against the direct one [-].
    """

    model: float
    flybar: float
    blade: float
    cross: float

    @property
    def slowdown(self) -> float:
        """``flybar / blade``: how much the flybar slows the rotor [-]."""
        return self.flybar / self.blade


def flybar_lag(study, params) -> FlybarLag:
    """The model's lag ``-a1/q`` and eq. ``16/(gamma Omega)`` (:func:`analysis.helicopter.derivatives.lag_time`).

    Parameters
    ----------
    study : analysis.helicopter.flapstudy.FlapStudy
        The flapping study of the model's rotor (``gains[("a1", "q")]``, ``gains[("a1", "p")]``) [s].
    params : analysis.helicopter.xcell.params.Params
        ``gamma_fb``, ``lock_number_mr`` [-] and ``Omega_nom`` [rad/s].

    Returns
    -------
    FlybarLag
        The lags [s] and the cross-term ratio [-].
    """
    lag = -study.gains[("a1", "q")]
    return FlybarLag(lag, lag_time(params.gamma_fb, params.Omega_nom),
                     lag_time(params.lock_number_mr, params.Omega_nom), abs(study.gains[("a1", "p")]) / lag)


@dataclass(frozen=True)
class SignSummary:
    """The sign checks on the published models and the errata of a chapter.

    Attributes
    ----------
    published : int
        Sign checks on the published R50 and AF25B models [-].
    passed : int
        Those that pass [-].
    errata : list of str
        Ids of the checks with the verdict "erratum", in the log's order.
    """

    published: int
    passed: int
    errata: list


def sign_summary(log: CheckLog) -> SignSummary:
    """Count the ``<chapter>.sign_*_r50`` and ``*_af25b`` checks that pass, and list the errata.

    Parameters
    ----------
    log : analysis.base.checks.CheckLog
        The chapter's checks so far.

    Returns
    -------
    SignSummary
        The counts [-] and the errata's ids.
    """
    pub = [c for c in log.checks if c.id.startswith(f"{log.chapter}.sign_") and c.id.endswith(("_r50", "_af25b"))]
    return SignSummary(len(pub), sum(c.verdict == "pass" for c in pub),
                       [c.id for c in log.checks if c.verdict == "erratum"])
