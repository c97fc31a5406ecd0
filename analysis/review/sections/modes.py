"""Section 5: the modes, named from the states that carry them."""

from __future__ import annotations

from analysis.base.checks import CheckLog
from analysis.base.config import EXTRA_SHARE
from analysis.base.states import rigid_and_extra
from analysis.numerics.modes import REVIEW_SIGNATURES, modal_analysis, rigid_body_name
from analysis.review.inference import effective_A
from analysis.review.sections.context import Review

__all__ = ["review_modes", "mode_table"]


def mode_table(model, A, flight: str):
    """The review's modes of a model: :func:`~analysis.numerics.modes.modal_analysis` of ``A`` with the review's
    signatures, in the model's flight regime, extra states named apart.

    Parameters
    ----------
    model : analysis.io.LinearModel
        The model (its states).
    A : ndarray, shape (n, n)
        The state matrix to analyse [1/s in the model's units] (:func:`~analysis.review.effective_A`).
    flight : {"hover", "forward"}
        The flight regime (:func:`~analysis.review.sections.trim.review_trim`).

    Returns
    -------
    analysis.numerics.modes.ModeTable
        The modes.
    """
    _, extra = rigid_and_extra(model.states)
    return modal_analysis(A, model.states, REVIEW_SIGNATURES, flight=flight or None, extra=extra or None,
                          extra_share=EXTRA_SHARE)


def review_modes(rv: Review, log: CheckLog):
    """Modes named from the states that carry them and the flight regime (the rule of
    :data:`~analysis.numerics.modes.SIGNATURES`); extra states get modes of their own (never a rigid-body name
    such as phugoid).

    Parameters
    ----------
    rv : Review
        The review after :func:`review_trim` (the modes are those of :func:`~analysis.review.effective_A`);
        ``modes`` is set.
    log : CheckLog
        Where the check goes (with extra states only).

    Returns
    -------
    analysis.numerics.modes.ModeTable
        The modes.
    """
    m = rv.model
    rigid, extra = rigid_and_extra(m.states)
    modes = mode_table(m, effective_A(m, rv.trim), rv.flight)
    rv.modes = modes
    if extra:
        carried = [md for md in modes if sum(md.participation[s] for s in extra) > EXTRA_SHARE]
        bad = [md.name for md in carried if rigid_body_name(md.name)]
        log.property("modes.extra_named", "modes carried by the extra states "
                     f"({', '.join(extra)}) for more than {EXTRA_SHARE:.2f} of their participation, and their names",
                     "; ".join(md.name for md in carried) or "none", not bad,
                     "named after the extra states, never after a rigid-body mode",
                     source="Sect. 3.6 text (modes named from eigenvectors); eq. (3.8)")
    return modes
