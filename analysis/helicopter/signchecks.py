"""The signs Sect. 3.4 argues for the stability and control derivatives, checked on one value and logged."""

from __future__ import annotations

from analysis.base.checks import Check, CheckLog
from analysis.helicopter.derivatives import Claim, sign_holds

__all__ = ["near_zero_reference", "sign_expectation", "log_sign"]


def near_zero_reference(values: dict, claim: Claim) -> float | None:
    """The derivative a "close to zero" claim is measured against, from a model's values.

    Parameters
    ----------
    values : dict
        Derivative key -> value of one model [unit of each derivative].
    claim : analysis.helicopter.derivatives.Claim
        The claim (its ``near_zero_reference``, e.g. ``"Mu"`` for ``Mw`` at hover).

    Returns
    -------
    float or None
        The reference's value, or None when the claim has none (or the model lacks it).
    """
    return values.get(claim.near_zero_reference) if claim.near_zero_reference else None


def sign_expectation(claim: Claim, expected: str, reference: float | None, fraction: float) -> str:
    """The expectation of a sign check in words (``"<0"``, or ``"|value| < 0.1 |Mu| = 0.0123"`` for ``~0``).

    Parameters
    ----------
    claim : analysis.helicopter.derivatives.Claim
        The claim.
    expected : str
        ``"<0"``, ``">0"`` or ``"~0"``.
    reference : float or None
        The near-zero reference's value (for ``~0``) [unit of the derivative].
    fraction : float
        Fraction of ``|reference|`` below which a value is close to zero [-].

    Returns
    -------
    str
        The expectation.
    """
    if expected == "~0":
        return f"|value| < {fraction:g} |{claim.near_zero_reference}| = {fraction * abs(reference):.4g}"
    return expected


def log_sign(log: CheckLog, cid: str, claim: Claim, value: float, expected: str, what: str, unit: str,
             source: str, reference: float | None = None, fraction: float = 0.1,
             erratum: str | None = None) -> Check:
    """Check one derivative's sign against the text's claim and log it as a property.

    Parameters
    ----------
    log : analysis.base.checks.CheckLog
        The chapter's log.
    cid : str
        Check id within the chapter.
    claim : analysis.helicopter.derivatives.Claim
        The claim (name, key, near-zero reference).
    value : float
        The derivative [unit].
    expected : str
        ``"<0"``, ``">0"`` or ``"~0"`` (:func:`analysis.helicopter.derivatives.expected_sign`).
    what : str
        Which model and condition, for the quantity text.
    unit : str
        Unit of the derivative.
    source : str
        What the check rests on.
    reference : float, optional
        The near-zero reference's value [unit of the derivative].
    fraction : float
        Fraction of ``|reference|`` for ``~0`` [-].
    erratum : str, optional
        The explanation when the claim does not hold.

    Returns
    -------
    analysis.base.checks.Check
        The logged check (its ``verdict`` for a table).
    """
    holds = sign_holds(value, expected, reference, fraction)
    return log.property(cid, f"{claim.key} ({claim.name}), {what} [{unit}]", value, holds,
                        sign_expectation(claim, expected, reference, fraction), source=source, unit=unit,
                        erratum=erratum)
