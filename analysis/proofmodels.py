"""Model files the project builds itself to prove the generic review: X-Cell linearizations, the AF25B permuted.

``python -m analysis.modelfile export-proof --out build/models`` writes (same sources, same bytes):

* ``r50_hover.toml``, ``af25b_40kt.toml``: the project's data files of eqs. (3.25) and (3.28), copied byte for
  byte (the review reads the published-model format directly);
* ``af25b_40kt_permuted.toml``: the AF25B with its states in another order (rows and columns of A permuted
  together, every published value and finding kept): the review must give the same verdicts;
* ``xcell_hover_12.toml``, ``xcell_hover_8.toml``, ``xcell_10mps_12.toml`` (rotor states kept: flapping a1, b1,
  rotor speed Omega, governor integral omega_i) and ``xcell_10mps_8.mat`` (rotor states eliminated, MATLAB
  format): linearizations of the project's X-Cell 60 model (:mod:`analysis.linmodel`) at hover and 10 m/s, SI,
  with the trim declared and the linearization's accuracy as ``atol``.

A copy with planted errors (:func:`planted_errors`, ``python -m analysis.modelfile export-planted --out DIR``) is
for the tests and ``make review``, never the report.
"""

from __future__ import annotations

import shutil
from pathlib import Path

import numpy as np

from .data import DATA_DIR, LinearModel, Published, load_toml
from .modelfile import dump_toml, write_mat, write_toml

__all__ = ["PERMUTATION", "LINEARIZATION_ATOL", "PROOF_FILES", "xcell_models", "permuted_af25b", "planted_errors",
           "planted_toml", "export_proof"]

#: State order of the permuted AF25B (lateral first, each block reversed).
PERMUTATION = ("phi", "r", "p", "v", "theta", "q", "w", "u")
#: Declared accuracy of the X-Cell linearizations' entries [unit of the entry]: central differences with the
#: default steps of analysis.linearize (chapter linearization studies truncation against round-off; the
#: gravity and kinematic entries are exact to far better than this).
LINEARIZATION_ATOL = 1e-6
#: Sensors of the exported C (attitude and rate gyros, eq. (3.15) with states measured directly).
SENSORS = ("p", "q", "r", "theta", "phi")


def xcell_models() -> dict:
    """The X-Cell linearizations as :class:`LinearModel` objects, keyed by file name."""
    from .linmodel import linearize_full, output_matrix, quasi_static_reduction
    from .trim import level_flight, trim
    from .xcell import Helicopter, load_params

    params = load_params("xcell60")
    heli = Helicopter(params)
    out = {}
    for V, tag in ((0.0, "hover"), (10.0, "10mps")):
        tr = trim(level_flight(V), heli)
        full = linearize_full(tr, heli)
        red = quasi_static_reduction(full)
        errata = _mw_erratum(tr, heli, red, "hover" if V == 0.0 else "forward")
        for lin, n in ((full, 12), (red, 8)):
            x0 = dict(zip(lin.states, lin.x0))
            src = (f"analysis.linmodel.linearize_full of the X-Cell 60 model (analysis/data/xcell60.toml) trimmed "
                   f"in level flight at V = {V:g} m/s (analysis.trim.level_flight)"
                   + ("" if n == 12 else ", rotor states eliminated by analysis.linmodel.quasi_static_reduction"))
            tsrc = f"trim of the nonlinear model at V = {V:g} m/s (analysis.trim)"
            trim_d = {"theta0": Published(float(x0["theta"]), "rad", tsrc), "phi0": Published(float(x0["phi"]), "rad", tsrc),
                      "U0": Published(float(x0["u"]), "m/s", tsrc), "V0": Published(float(x0["v"]), "m/s", tsrc),
                      "W0": Published(float(x0["w"]), "m/s", tsrc),
                      "g": Published(float(lin.g), "m/s^2", "analysis/data/xcell60.toml (parameter g)",
                                     quantity="exact g")}
            C = output_matrix(lin.states, SENSORS)
            m = LinearModel(name=f"xcell_{tag}_{n}", title=f"X-Cell 60, level flight at {V:g} m/s, {n} states "
                            + ("(rotor flapping, rotor speed and governor kept)" if n == 12 else
                               "(rotor states eliminated)"),
                            A=lin.A.copy(), B=lin.B.copy(), states=list(lin.states), inputs=list(lin.inputs),
                            state_units=list(lin.state_units), input_units=list(lin.input_units), source=src,
                            sources={"A": src, "B": src, "C": "sensors p, q, r, theta, phi measured directly"},
                            C=C, D=np.zeros((C.shape[0], lin.B.shape[1])), outputs=[f"{s}_meas" for s in SENSORS],
                            output_units=[lin.state_units[lin.states.index(s)] for s in SENSORS], units="SI",
                            trim=trim_d, entry_atol={"A": LINEARIZATION_ATOL, "B": LINEARIZATION_ATOL},
                            rotor_rotation="counter-clockwise" if params.rotation > 0 else "clockwise",
                            meta={"errata": errata} if errata else {})
            out[f"xcell_{tag}_{n}"] = m
    return out


def _mw_erratum(tr, heli, lin, flight: str) -> dict:
    """The finding of chapter derivatives about Mw, computed for this trim when the review's sign check of Mw
    fails: Sect. 3.4 argues the sign of the rotor's Mw; the X-Cell's horizontal tail adds its own (component
    build-up of analysis.derivatives, quasi-static derivatives at this trim)."""
    from .derivatives import BUILDUP, COMPONENT_OFF, buildup, expected_sign, load_claims, near_zero_fraction, \
        sign_holds

    frac, _ = near_zero_fraction()
    claim = next(c for c in load_claims() if c.key == "Mw")
    exp = expected_sign(claim, flight)
    A = lin.A
    iq, iw, iu = (lin.states.index(s) for s in ("q", "w", "u"))
    if sign_holds(A[iq, iw], exp, A[iq, iu], frac):
        return {}
    b = buildup(tr, heli, {"complete": {}, "main rotor alone": BUILDUP["main rotor alone"],
                           "without horizontal tail": COMPONENT_OFF["horizontal tail"]}, ["Mu", "Mw"])
    mw, mu = b["complete"]["Mw"], b["complete"]["Mu"]
    rotor = b["main rotor alone"]["Mw"]
    tail = mw - b["without horizontal tail"]["Mw"]
    rotor_ok = sign_holds(rotor, exp, b["main rotor alone"]["Mu"], frac)
    return {"sign.Mw": (
        f"Sect. 3.4 argues Mw {exp} at {flight} for the rotor ({claim.applies_to or 'the helicopter'}). The "
        f"X-Cell's Mw (quasi-static, dimensional) is {mw:.4g} N s with Mu = {mu:.4g} N s: the horizontal tail "
        f"contributes {tail:.4g} N s of it ({100 * tail / mw:.0f} %), the main rotor alone gives {rotor:.4g} N s "
        f"({'which has' if rotor_ok else 'which does not have'} the argued sign); computed by component build-up "
        f"(analysis.derivatives.buildup) at this trim, as in chapter derivatives.")}


def permuted_af25b(order=PERMUTATION) -> str:
    """The AF25B data file with its states in ``order`` (TOML text): A permuted, everything else kept."""
    d = load_toml("af25b_40kt")
    d.pop("__file__")
    d.pop("extraction", None)  # the verbatim PDF extraction is in eq. (3.28)'s order; it does not apply here
    mod = d["model"]
    states = list(mod["states"])
    perm = [states.index(s) for s in order]
    A = np.array(mod["A"]["rows"], dtype=float)[np.ix_(perm, perm)]
    mod["states"] = list(order)
    mod["state_units"] = [mod["state_units"][k] for k in perm]
    mod["A"]["rows"] = A.tolist()
    mod["A"]["source"] += f"; states permuted to {', '.join(order)} (analysis.proofmodels)"
    d["title"] += ", states permuted"
    return ("# The AF25B model of analysis/data/af25b_40kt.toml with its states permuted "
            "(written by analysis.proofmodels; do not edit).\n" + dump_toml(d))


def planted_errors() -> tuple[LinearModel, dict]:
    """The AF25B with three transcription errors planted: a sign flip of Mu (3,1), a decimal shift of the
    gravity term (1,4) and two kinematic digits swapped in (8,7). Returns the model and ``{(row, col): value}``."""
    from .data import load_linear_model
    from .review import inject

    base = load_linear_model("af25b_40kt")
    changes = {("q", "u"): -base.entry("q", "u"), ("u", "theta"): base.entry("u", "theta") / 10.0,
               ("phi", "r"): -0.1739}
    return inject(base, changes, title=base.title + " (planted errors)"), changes


#: File names of the proof models, in report order.
PROOF_FILES = ("r50_hover.toml", "af25b_40kt.toml", "af25b_40kt_permuted.toml", "xcell_hover_12.toml",
               "xcell_hover_8.toml", "xcell_10mps_12.toml", "xcell_10mps_8.mat")


def _publish(tmp: Path, out: Path) -> list[Path]:
    """Move the files of ``tmp`` into ``out``, leaving a file untouched (same bytes, same time stamp) when its
    content did not change, so that only the review chapters of changed models are rebuilt."""
    paths = []
    for name in PROOF_FILES:
        src, dst = tmp / name, out / name
        if dst.exists() and dst.read_bytes() == src.read_bytes():
            src.unlink()
        else:
            src.replace(dst)
        paths.append(dst)
    shutil.rmtree(tmp)
    return paths


def export_proof(out: str | Path) -> list[Path]:
    """Write the proof models (:data:`PROOF_FILES`) into ``out``, changed files only; return their paths."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    tmp = out / ".export-tmp"
    shutil.rmtree(tmp, ignore_errors=True)
    tmp.mkdir()
    for name in ("r50_hover", "af25b_40kt"):
        shutil.copyfile(DATA_DIR / f"{name}.toml", tmp / f"{name}.toml")
    (tmp / "af25b_40kt_permuted.toml").write_text(permuted_af25b())
    header = ["Linear model of the project's X-Cell 60 (written by python -m analysis.modelfile export-proof;",
              "do not edit). Entries are central differences, accurate to the declared atol."]
    for name, m in xcell_models().items():
        if name == "xcell_10mps_8":
            write_mat(tmp / f"{name}.mat", m)
        else:
            write_toml(tmp / f"{name}.toml", m, header=header, extra={"rotor_rotation": m.rotor_rotation})
    return _publish(tmp, out)


def planted_toml() -> str:
    """The AF25B data file with the errors of :func:`planted_errors` planted (TOML text), for ``make review``."""
    d = load_toml("af25b_40kt")
    d.pop("__file__")
    d.pop("extraction", None)
    m, changes = planted_errors()
    d["model"]["A"]["rows"] = m.A.tolist()
    d["model"]["A"]["source"] += "; WITH PLANTED ERRORS at " + ", ".join(
        f"({m.index(r) + 1},{m.index(c) + 1})" for r, c in changes)
    d["title"] += " (planted errors: the review must fail)"
    return ("# The AF25B of analysis/data/af25b_40kt.toml with three planted transcription errors (written by\n"
            "# analysis.proofmodels for make review; never part of the report).\n" + dump_toml(d))
