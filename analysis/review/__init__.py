"""Generic review of a linear helicopter model: structure, trim inference, sanity, signs, modes, published values.

The review of one model file is a sequence of sections, each a function that takes the model (and what earlier
sections found), records its checks in a :class:`analysis.checks.CheckLog` and returns a result object:

1. :func:`review_structure` (shape, names, units; rigid-body and extra states);
2. :func:`review_trim` (``theta0``, ``phi0`` and ``g`` by least squares from the gravity and kinematic entries of
   eqs. (3.10)-(3.13), residuals and the uncertainty the printed precision allows; ``U0, V0, W0`` from the
   velocity terms; declared trim and unit system against the matrix);
3. :func:`review_sanity` (the sanity table of :mod:`analysis.sanity` on the rigid-body entries);
4. :func:`review_signs` (the derivative signs Sect. 3.4 argues for, :mod:`analysis.derivatives`);
5. :func:`review_modes` (modes named from eigenvectors, extra states named on their own);
6. :func:`review_coupling` and :func:`review_controllability` (eq. (3.9) blocks; rank by SVD and PBH);
7. :func:`review_published` (every published value of the file);

and :func:`check_power` injects transcription errors and reports which the checks detect. :func:`run_checks` runs
sections 1-5 and 7 into one log, section 6's controllability part too when the file publishes controllability or
observability (what the check-power study re-runs on every injected copy).

Modules: :mod:`~analysis.review.entries` (each entry's accuracy and printed text), :mod:`~analysis.review.inference`
(the trim from the entries), :mod:`~analysis.review.sections` (the sections above and :func:`run_checks`) and
:mod:`~analysis.review.power` (planted errors). Thresholds and rules are in :mod:`analysis.config`.
"""

from ..checks import safe_id
from ..config import EXTRA_SHARE, G_RTOL, HOVER_SPEED, REVIEW_RULES, ZEROS_SHIFT, rules
from ..modes import REVIEW_SIGNATURES
from ..states import GRAVITY_ENTRIES, KINEMATIC_ENTRIES, VELOCITY_ENTRIES
from .entries import entry_tolerance, printed_text
from .inference import TrimEstimate, effective_A, infer_trim, trim_from_values, trim_observations
from .power import (
                    ERROR_CLASSES,
                    Injection,
                    LocalizationStudy,
                    PowerResult,
                    check_power,
                    inject,
                    injections,
                    localization_study,
)
from .sections import (
                    Coupling,
                    ErrataLog,
                    Reduction,
                    Review,
                    Structure,
                    coupling,
                    quasi_static,
                    review_controllability,
                    review_coupling,
                    review_modes,
                    review_published,
                    review_sanity,
                    review_signs,
                    review_structure,
                    review_trim,
                    run_checks,
                    zeros_shift,
)

#: The review's rules (:data:`analysis.config.REVIEW_RULES`, under its former name).
DEFAULTS = REVIEW_RULES

__all__ = ["Structure", "TrimEstimate", "Review", "ERROR_CLASSES", "GRAVITY_ENTRIES", "KINEMATIC_ENTRIES",
           "VELOCITY_ENTRIES", "HOVER_SPEED", "G_RTOL", "ZEROS_SHIFT", "EXTRA_SHARE", "REVIEW_SIGNATURES",
           "entry_tolerance", "safe_id", "review_structure", "infer_trim", "review_trim", "review_sanity",
           "review_signs", "review_modes", "review_coupling", "coupling", "Coupling", "zeros_shift",
           "review_controllability", "review_published", "run_checks", "inject", "injections", "Injection",
           "check_power", "trim_from_values", "ErrataLog", "effective_A", "DEFAULTS", "REVIEW_RULES", "rules",
           "trim_observations", "printed_text", "quasi_static", "Reduction", "PowerResult", "LocalizationStudy",
           "localization_study"]
