"""The derivatives chapter's studies as records: the sign checks, the component build-up, the blow-back variant."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Mapping, Sequence

from analysis.base.checks import CheckLog
from analysis.helicopter.derivatives import (BUILDUP, COMPONENT_OFF, buildup, contributions, expected_sign,
                                             flapping_gains, hub_moment_per_tilt, model_normalised,
                                             normalised_derivative, normalised_unit, published_derivative, sign_holds)
from analysis.helicopter.linmodel import linearize_full, linearize_trim
from analysis.helicopter.signchecks import log_sign, near_zero_reference
from analysis.helicopter.trim import level_flight, trim
from analysis.io import matrix_field

__all__ = ["claim_keys", "condition_derivatives", "normalised_table", "published_table", "published_af25b", "HoverMw",
           "hover_mw", "log_sign_checks", "ComponentBuildup", "component_buildup", "log_lateral_checks",
           "BlowBackVariant", "blow_back_variant", "log_flap_checks", "log_rate_checks", "log_rotation_checks"]


def claim_keys(claims) -> tuple[list[str], list[str], list[str], dict]:
    """The keys of the claims, those of the stability and of the control derivatives, and the claims by key.

    Parameters
    ----------
    claims : sequence of analysis.helicopter.derivatives.Claim
        The claims, in the text's order.

    Returns
    -------
    keys, stability, controls : list of str
        All keys, those that are not control derivatives and those that are, in the claims' order.
    by_key : dict
        Key -> claim.
    """
    return ([c.key for c in claims], [c.key for c in claims if not c.is_control],
            [c.key for c in claims if c.is_control], {c.key: c for c in claims})


def condition_derivatives(trims: Mapping, heli) -> dict:
    """The dimensional derivatives of the linear model at each trim (:func:`analysis.helicopter.linmodel.linearize_trim`).

    Parameters
    ----------
    trims : mapping
        Condition -> :class:`analysis.helicopter.trim.TrimResult`.
    heli : analysis.helicopter.xcell.Helicopter
        The helicopter.

    Returns
    -------
    dict
        Condition -> :class:`analysis.helicopter.dimensional.Derivatives` [SI], in the order of ``trims``.
    """
    return {c: linearize_trim(t, heli).derivatives() for c, t in trims.items()}


def normalised_table(derivs: Mapping, keys: Sequence[str], to_ft: bool = False) -> dict:
    """The model's normalised derivatives per condition (``X/m``, ``M/Iyy`` ...), in SI or feet-based units.

    Parameters
    ----------
    derivs : mapping
        Condition -> :class:`analysis.helicopter.dimensional.Derivatives`.
    keys : sequence of str
        The derivatives.
    to_ft : bool
        Convert lengths to feet (:func:`analysis.helicopter.derivatives.model_normalised`).

    Returns
    -------
    dict
        Condition -> key -> value [SI or ft-based units].
    """
    return {c: {k: model_normalised(derivs[c], k, to_ft=to_ft) for k in keys} for c in derivs}


def published_af25b(af: Mapping, keys: Sequence[str]) -> dict:
    """The AF25B's normalised stability derivatives from the A matrix of its data file (eq. 3.28; it has no B).

    Parameters
    ----------
    af : mapping
        The loaded ``af25b_40kt`` file (:func:`analysis.io.load_toml`: ``model.A``, ``model.states``).
    keys : sequence of str
        The derivatives (:func:`analysis.helicopter.derivatives.normalised_derivative` of the A entry).

    Returns
    -------
    dict
        Key -> value [the file's units], in the order of ``keys``.
    """
    A = matrix_field(af["model"]["A"], af["__file__"], "model.A.", (8, 8))
    states = af["model"]["states"]
    return {k: normalised_derivative(A, None, states, [], k) for k in keys}


def published_table(model, keys: Sequence[str], allowed: Sequence[str]) -> dict:
    """The derivatives a published linear model has, among ``keys`` and ``allowed``, in the order of ``keys``.

    Parameters
    ----------
    model : analysis.io.LinearModel
        The published model (:func:`analysis.helicopter.derivatives.published_derivative`).
    keys : sequence of str
        The derivatives asked for.
    allowed : sequence of str
        Those to keep (the stability derivatives).

    Returns
    -------
    dict
        Key -> normalised value [the model's units], only where the model has it.
    """
    values = {k: published_derivative(model, k) for k in keys}
    return {k: v for k, v in values.items() if v is not None and k in allowed}


@dataclass(frozen=True)
class HoverMw:
    """The X-Cell's ``Mw`` at hover, the main rotor's part and the horizontal tail's, against ``Mu``.

    Attributes
    ----------
    total : float
        ``Mw`` of the helicopter [N s].
    rotor : float
        ``Mw`` of the main rotor alone [N s].
    tail : float
        The horizontal tail's contribution, complete minus without the tail [N s].
    mu : float
        ``Mu`` of the helicopter, the near-zero reference [N s].
    fraction : float
        ``Mw`` is close to zero when below this fraction of ``Mu`` in magnitude [-].
    """

    total: float
    rotor: float
    tail: float
    mu: float
    fraction: float

    @property
    def near_zero(self) -> bool:
        """``Mw`` close to zero as Sect. 3.4 says (:func:`analysis.helicopter.derivatives.sign_holds`, ``"~0"``)."""
        return sign_holds(self.total, "~0", self.mu, self.fraction)

    def erratum(self, l_ht: float, R_mr: float) -> str | None:
        """The finding when ``Mw`` is not close to zero: the tail in the downwash carries it; ``None`` otherwise.

        Parameters
        ----------
        l_ht : float
            The horizontal tail's distance behind the c.g. [m].
        R_mr : float
            The main rotor's radius [m].

        Returns
        -------
        str or None
            The erratum text with the ratios ``Mw/Mu`` of the rotor and of the helicopter and the tail's share.
        """
        if self.near_zero:
            return None
        return (f"Sect. 3.4 says Mw is close to zero at hover. It holds for the X-Cell's main rotor alone (|Mw|/|Mu| = "
                f"{abs(self.rotor / self.mu):.3f}) but not for the helicopter ({abs(self.total / self.mu):.3f}): the "
                f"horizontal tail, {l_ht:g} m behind the c.g. and so inside the rotor radius {R_mr:g} m, is in the "
                f"hover downwash and contributes {self.tail:.4g} N s of the {self.total:.4g} N s "
                f"({100 * self.tail / self.total:.0f} %). The statement holds for the rotor; for a stabilizer in the "
                f"downwash (which the text itself mentions under Mu) it is incomplete.")


def hover_mw(hover_trim, heli, derivs, fraction: float) -> HoverMw:
    """``Mw`` at hover split into the main rotor's and the horizontal tail's parts (a build-up at the hover trim).

    The tail's part is ``Mw(complete) - Mw(without horizontal tail)``.

    Parameters
    ----------
    hover_trim : analysis.helicopter.trim.TrimResult
        The hover trim of the complete helicopter.
    heli : analysis.helicopter.xcell.Helicopter
        The complete helicopter.
    derivs : analysis.helicopter.dimensional.Derivatives
        The complete helicopter's derivatives at hover (``Mw``, ``Mu`` [N s]).
    fraction : float
        The near-zero fraction [-].

    Returns
    -------
    HoverMw
        The parts.
    """
    parts = buildup(hover_trim, heli, {"main rotor alone": BUILDUP["main rotor alone"],
                                       "without horizontal tail": COMPONENT_OFF["horizontal tail"]}, ["Mu", "Mw"])
    mw = derivs["Mw"]
    return HoverMw(mw, parts["main rotor alone"]["Mw"], mw - parts["without horizontal tail"]["Mw"], derivs["Mu"],
                   fraction)


def log_sign_checks(log: CheckLog, claims, xcell: Mapping, r50: Mapping, af25b: Mapping, *, convention: Mapping,
                    convention_source: str, rotation: float, V_F: float, fraction: float, mw_hover_erratum,
                    source_r50: str, source_af: str) -> dict:
    """Log the sign of every claimed derivative: the X-Cell at hover and in forward flight, the R50, the AF25B.

    Per claim, in order: ``sign_<key>_xcell_hover``, ``sign_<key>_xcell_forward`` (not for ``Mw`` forward, which
    Sect. 3.4 states for the rotor alone: verdict ``"build-up"``), ``sign_<key>_r50`` and ``sign_<key>_af25b`` when
    the published model has the derivative. Control powers are checked against the model's input convention.

    Parameters
    ----------
    log : analysis.base.checks.CheckLog
        The chapter's checks.
    claims : sequence of analysis.helicopter.derivatives.Claim
        The claims of Sect. 3.4.
    xcell : mapping
        ``"hover"`` and ``"forward"`` -> key -> normalised X-Cell derivative [SI, per unit mass or inertia].
    r50, af25b : mapping
        Key -> normalised derivative of the published R50 (eq. 3.25) and AF25B (eq. 3.28) [ft-based units].
    convention : mapping
        Control key -> expected sign under the X-Cell's input convention (``"<0"``, ``">0"``).
    convention_source : str
        The source of those signs.
    rotation : float
        The X-Cell's rotation, +1 counter-clockwise [-].
    V_F : float
        The forward-flight speed [m/s].
    fraction : float
        The near-zero fraction [-].
    mw_hover_erratum : str or None
        The erratum of ``Mw`` at hover (:meth:`HoverMw.erratum`).
    source_r50, source_af : str
        The equations of the published values.

    Returns
    -------
    dict
        ``(key, condition)`` -> verdict, the condition one of ``"hover"``, ``"forward"``, ``"r50"``, ``"af25b"``.
    """
    verdicts = {}
    for cl in claims:
        k = cl.key
        unit_si, unit_ft = normalised_unit(k, "m"), normalised_unit(k, "ft")
        for cond in ("hover", "forward"):
            exp = convention[k] if cl.is_control else expected_sign(cl, cond, rotation)
            src = convention_source if cl.is_control else cl.source
            what = f"X-Cell {'hover' if cond == 'hover' else f'{V_F:g} m/s'}, normalised"
            if k == "Mw" and cond == "forward":
                mark = "build-up"  # stated for the rotor alone (the X-Cell has a stabilizer): checked by the build-up
            else:
                err = mw_hover_erratum if (k == "Mw" and cond == "hover") else None
                mark = log_sign(log, f"sign_{k}_xcell_{cond}", cl, xcell[cond][k], exp, what, unit_si, src,
                                near_zero_reference(xcell[cond], cl), fraction, err).verdict
            verdicts[(k, cond)] = mark
        if k in r50:
            verdicts[(k, "r50")] = log_sign(log, f"sign_{k}_r50", cl, r50[k], cl.hover, "R50 hover, eq. (3.25)",
                                            unit_ft, f"{cl.source}; value {source_r50}", near_zero_reference(r50, cl),
                                            fraction).verdict
        if k in af25b:
            verdicts[(k, "af25b")] = log_sign(log, f"sign_{k}_af25b", cl, af25b[k], cl.forward,
                                              "AF25B 40 kt, eq. (3.28)", unit_ft, f"{cl.source}; value {source_af}",
                                              fraction=fraction).verdict
    return verdicts


@dataclass(frozen=True)
class ComponentBuildup:
    """The X-Cell's derivatives with one component removed or changed, and each component's contribution.

    Attributes
    ----------
    configs : dict
        Configuration name -> parameter changes [SI]: :data:`analysis.helicopter.derivatives.BUILDUP`, the fin
        below the c.g., the c.g. ahead of and behind the shaft.
    tables : dict
        Condition -> :func:`analysis.helicopter.derivatives.buildup` of ``configs`` [SI].
    contrib : dict
        Condition -> contribution -> key -> value [SI]: the components, ``"fin below c.g."`` (minus no fin),
        ``"c.g. forward"`` and ``"c.g. aft"`` (minus complete).
    dx_cg : float
        The c.g. shift [m].
    h_fin : float
        The fin's height above the c.g. as modelled [m].
    """

    configs: dict
    tables: dict
    contrib: dict
    dx_cg: float
    h_fin: float

    def share(self, condition: str, parts: Sequence[str], key: str) -> float:
        """The share of the complete helicopter's derivative from some contributions, ``sum(parts) / complete`` [-].

        Parameters
        ----------
        condition : str
            ``"hover"`` or ``"forward"``.
        parts : sequence of str
            Contribution names.
        key : str
            The derivative.

        Returns
        -------
        float
            The share [-].
        """
        c = self.contrib[condition]
        total = 0.0
        for p in parts:
            total = total + c[p][key]
        return total / self.tables[condition]["complete"][key]


def component_buildup(trims: Mapping, heli, keys: Sequence[str], dx_cg: float, h_fin: float) -> ComponentBuildup:
    """Build up the derivatives component by component at each trim, with the fin moved below and the c.g. moved.

    Parameters
    ----------
    trims : mapping
        Condition -> trim of the complete helicopter.
    heli : analysis.helicopter.xcell.Helicopter
        The complete helicopter.
    keys : sequence of str
        The derivatives.
    dx_cg : float
        The c.g. shift ahead of and behind the shaft [m].
    h_fin : float
        The fin's height above the c.g.; "fin below c.g." moves it by ``-2 h_fin`` [m].

    Returns
    -------
    ComponentBuildup
        The tables and contributions.
    """
    configs = dict(BUILDUP)
    configs["fin below c.g."] = {"dh_vf": -2.0 * h_fin}
    configs["c.g. forward"] = {"x_cg": dx_cg}
    configs["c.g. aft"] = {"x_cg": -dx_cg}
    tables = {c: buildup(trims[c], heli, configs, keys) for c in trims}
    contrib = {c: contributions(tables[c], keys) for c in trims}
    for c in trims:
        bu = tables[c]
        contrib[c]["fin below c.g."] = {k: bu["fin below c.g."][k] - bu["without vertical fin"][k] for k in keys}
        contrib[c]["c.g. forward"] = {k: bu["c.g. forward"][k] - bu["complete"][k] for k in keys}
        contrib[c]["c.g. aft"] = {k: bu["c.g. aft"][k] - bu["complete"][k] for k in keys}
    return ComponentBuildup(configs, tables, contrib, dx_cg, h_fin)


def log_lateral_checks(log: CheckLog, bu: ComponentBuildup, h_tr: float, V_F: float) -> None:
    """Log, per condition, the signs of the lateral-directional contributions (Sect. 3.4, Lv and Nv bullets).

    Per condition: ``lv_rotor``, ``lv_fin_above``, ``lv_fin_below``, ``lv_tail_rotor``, ``nv_tail_rotor``,
    ``nv_fin`` and ``nv_sources`` (tail rotor and fin give more than 0.9 of ``Nv``), each suffixed ``_<condition>``.

    Parameters
    ----------
    log : analysis.base.checks.CheckLog
        The chapter's checks.
    bu : ComponentBuildup
        The build-up.
    h_tr : float
        The tail rotor's height above the c.g. [m].
    V_F : float
        The forward-flight speed [m/s].
    """
    for c, cc in bu.contrib.items():
        cond = "hover" if c == "hover" else f"{V_F:g} m/s"
        log.property(f"lv_rotor_{c}", f"Lv of the main rotor alone, {cond} [N s]", cc["main rotor"]["Lv"],
                     cc["main rotor"]["Lv"] < 0, "< 0 (left roll in a right sideslip)", source="Sect. 3.4, Lv bullet",
                     unit="N s")
        log.property(f"lv_fin_above_{c}", f"fin {bu.h_fin:g} m above the c.g.: contribution to Lv, {cond} [N s]",
                     cc["vertical fin"]["Lv"], cc["vertical fin"]["Lv"] < 0, "< 0 (stabilizing)",
                     source="Sect. 3.4, Lv bullet", unit="N s")
        log.property(f"lv_fin_below_{c}", f"fin {bu.h_fin:g} m below the c.g.: contribution to Lv, {cond} [N s]",
                     cc["fin below c.g."]["Lv"], cc["fin below c.g."]["Lv"] > 0, "> 0 (destabilizing)",
                     source="Sect. 3.4, Lv bullet; Sect. 3.6 item 11", unit="N s")
        log.property(f"lv_tail_rotor_{c}", f"tail rotor {h_tr:g} m above the c.g.: contribution to Lv, {cond} [N s]",
                     cc["tail rotor"]["Lv"], cc["tail rotor"]["Lv"] < 0, "< 0 (stabilizing)",
                     source="Sect. 3.4, Lv bullet", unit="N s")
        log.property(f"nv_tail_rotor_{c}", f"tail rotor's contribution to Nv, {cond} [N s]", cc["tail rotor"]["Nv"],
                     cc["tail rotor"]["Nv"] > 0, "> 0", source="Sect. 3.4, Nv bullet", unit="N s")
        log.property(f"nv_fin_{c}", f"vertical fin's contribution to Nv, {cond} [N s]", cc["vertical fin"]["Nv"],
                     cc["vertical fin"]["Nv"] > 0, "> 0", source="Sect. 3.4, Nv bullet", unit="N s")
        nv_share = (cc["tail rotor"]["Nv"] + cc["vertical fin"]["Nv"]) / bu.tables[c]["complete"]["Nv"]
        log.property(f"nv_sources_{c}", f"share of Nv from tail rotor and fin, {cond} [-]", nv_share, nv_share > 0.9,
                     "> 0.9 (the main contributions)", source="Sect. 3.4, Nv bullet", unit="-")


@dataclass(frozen=True)
class BlowBackVariant:
    """The published blow-back (induced inflow) against a variant on the total inflow, in forward flight.

    Attributes
    ----------
    gain_published, gain_total : float
        Quasi-static aft flap ``a1`` per ``w`` of the published model and of the variant [rad s/m].
    k_tilt : float
        The variant's hub moment per disc tilt, ``K_beta + T h_mr`` [N m/rad].
    mw_rotor : float
        ``Mw`` of the variant's main rotor alone [N s].
    """

    gain_published: float
    gain_total: float
    k_tilt: float
    mw_rotor: float

    @property
    def flap_part(self) -> float:
        """The flap-back part of the variant rotor's ``Mw``, ``(K_beta + T h) a1_w`` [N s]."""
        return self.k_tilt * self.gain_total


def blow_back_variant(forward_trim, heli, V: float) -> BlowBackVariant:
    """Trim and linearize the helicopter with the blow-back on the total inflow (``k_blow_total = 1``) at ``V``.

    Parameters
    ----------
    forward_trim : analysis.helicopter.trim.TrimResult
        The published model's trim at ``V``.
    heli : analysis.helicopter.xcell.Helicopter
        The published helicopter.
    V : float
        The airspeed [m/s].

    Returns
    -------
    BlowBackVariant
        The flapping gains, the hub moment per tilt and the rotor's ``Mw``.
    """
    g_pub = flapping_gains(linearize_full(forward_trim, heli), ("w",))[("a1", "w")]
    heli_tot = heli.with_params(k_blow_total=1.0)
    trim_tot = trim(level_flight(V), heli_tot)
    g_tot = flapping_gains(linearize_full(trim_tot, heli_tot), ("w",))[("a1", "w")]
    bu_tot = buildup(trim_tot, heli_tot, {"main rotor alone": BUILDUP["main rotor alone"]}, ["Mw", "Zw"])
    P = heli.params
    k_tilt = hub_moment_per_tilt(P.K_beta, trim_tot.outputs["T_mr"], P.h_mr)
    return BlowBackVariant(g_pub, g_tot, k_tilt, bu_tot["main rotor alone"]["Mw"])


def log_flap_checks(log: CheckLog, flap: Mapping, equations: Mapping, rotor_names: Mapping) -> None:
    """Log the model's tip-path-plane tilt per body rate against eqs. (3.21)-(3.24), per rotation direction.

    The checks ``flap_<flap>_<rate>_<tag>``, tag ``ccw`` or ``cw`` (rtol 0.01).

    Parameters
    ----------
    log : analysis.base.checks.CheckLog
        The chapter's checks.
    flap : mapping
        Rotation (+1 counter-clockwise, -1 clockwise) [-] -> :class:`analysis.helicopter.flapstudy.FlapStudy`.
    equations : mapping
        ``(flap, rate)`` -> the equation's number, e.g. ``("a1", "q") -> "(3.21)"``.
    rotor_names : mapping
        Rotation -> its name.
    """
    for r, fs in flap.items():
        tag = "ccw" if r > 0 else "cw"
        for key, eq in equations.items():
            log.compare(f"flap_{key[0]}_{key[1]}_{tag}", f"{rotor_names[r]} rotor at hover: {key[0]} per {key[1]} [s]",
                        fs.gains[key], fs.formula[key], source=f"eq. {eq}, read as in this chapter", unit="s",
                        rtol=0.01)


def log_rate_checks(log: CheckLog, flap: Mapping, keys: Sequence[str], by_key: Mapping, rotor_names: Mapping) -> None:
    """Log, per rotation and rate derivative, the flapping prediction against the linear model and its sign.

    The checks ``flap_<key>_<tag>`` (rtol 0.03) and ``flap_sign_<key>_<tag>`` alternating, tag ``ccw`` or ``cw``.

    Parameters
    ----------
    log : analysis.base.checks.CheckLog
        The chapter's checks.
    flap : mapping
        Rotation [-] -> :class:`analysis.helicopter.flapstudy.FlapStudy`.
    keys : sequence of str
        The rate derivatives (``"Mq"``, ``"Lp"``, ``"Mp"``, ``"Lq"``) [N m s/rad].
    by_key : mapping
        Key -> its :class:`analysis.helicopter.derivatives.Claim`.
    rotor_names : mapping
        Rotation -> its name.
    """
    for r, fs in flap.items():
        tag = "ccw" if r > 0 else "cw"
        for k in keys:
            pred, lin_v = fs.pred[k], fs.rb["main rotor alone"][k]
            exp = expected_sign(by_key[k], "hover", r)
            log.compare(f"flap_{k}_{tag}", f"{rotor_names[r]} rotor at hover: {k} from the flapping response vs the "
                        "main rotor alone's linear model [N m s/rad]", pred, lin_v, source="eqs. (3.21)-(3.24) with "
                        "the hub moment per tilt", unit="N m s/rad", rtol=0.03)
            log.property(f"flap_sign_{k}_{tag}", f"{rotor_names[r]} rotor at hover: sign of the main rotor's {k} "
                         "[N m s/rad]", lin_v, sign_holds(lin_v, exp), exp, source=by_key[k].source,
                         unit="N m s/rad")


def log_rotation_checks(log: CheckLog, ccw: Mapping, cw: Mapping, units, by_key: Mapping) -> None:
    """Log the derivatives at hover for both rotation directions: mirrored, unchanged, and the text's signs.

    ``mirror_<key>`` (``Mp``, ``Lq``, ``N_theta_cr``: counter-clockwise equals minus clockwise, rtol 0.02),
    ``same_<key>`` (``Mq``, ``Lp``, ``Mu``, ``Zw``: equal, rtol 0.02) and ``text_sign_<key>_ccw`` (``Mp``, ``Lq``).

    Parameters
    ----------
    log : analysis.base.checks.CheckLog
        The chapter's checks.
    ccw, cw : mapping
        Key -> derivative of the complete helicopter with either rotation [SI].
    units : analysis.helicopter.dimensional.Derivatives
        Gives each key's unit (``unit(key)``).
    by_key : mapping
        Key -> its :class:`analysis.helicopter.derivatives.Claim`.
    """
    for k in ("Mp", "Lq", "N_theta_cr"):
        log.compare(f"mirror_{k}", f"{k} at hover: counter-clockwise vs minus clockwise [SI]", ccw[k], -cw[k],
                    source="Sect. 3.4 (signs argued for a counter-clockwise rotor)", unit=units.unit(k), rtol=0.02)
    for k in ("Mq", "Lp", "Mu", "Zw"):
        log.compare(f"same_{k}", f"{k} at hover: counter-clockwise vs clockwise [SI]", ccw[k], cw[k],
                    source="Sect. 3.4 (direct derivatives do not depend on the rotation)", unit=units.unit(k),
                    rtol=0.02)
    for k in ("Mp", "Lq"):
        log.property(f"text_sign_{k}_ccw", f"{k} of the counter-clockwise X-Cell at hover [N m s/rad]", ccw[k],
                     sign_holds(ccw[k], by_key[k].hover), by_key[k].hover, source=by_key[k].source, unit="N m s/rad")
