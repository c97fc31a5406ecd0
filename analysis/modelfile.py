"""Model files for review: the extended TOML format and MATLAB .mat files, validated into a LinearModel.

The extended TOML format is the project's published-model format (``analysis/data/r50_hover.toml``) with:

* ``[model.B]``, ``[model.C]``, ``[model.D]`` optional (an A-only model, like the AF25B of eq. (3.28), is valid);
  ``model.outputs`` and ``model.output_units`` name the rows of ``C``;
* states and inputs in any order, any number of extra states (flapping, stabilizer bar, inflow, rotor speed ...),
  each with a unit; the rigid-body states of eq. (3.8) are recognised by name (``u w q theta v p r phi``) and
  must carry the units of their kind (``ft/s`` or ``m/s``, ``rad/s``, ``rad``);
* ``units = "ft-slug"`` or ``"SI"`` (optional: inferred from the velocity states' units);
* ``velocity_terms = "included"`` (default: ``-W0``, ``+U0``, ``-U0`` ... are inside ``Xq``, ``Zq``, ``Yr``, as
  in eqs. (3.10)-(3.13)) or ``"excluded"``;
* ``rotor_rotation = "counter-clockwise"`` or ``"clockwise"`` (seen from above; optional, needed for the
  rotation-dependent signs of Sect. 3.4) and ``flight = "hover"`` or ``"forward"`` (optional, else inferred);
* ``[trim.<name>]`` for ``theta0, phi0`` (``deg`` or ``rad``), ``U0, V0, W0`` (``ft/s`` or ``m/s``), ``g``
  (``ft/s^2`` or ``m/s^2``), each with ``value``, ``unit``, ``source`` and optionally ``exact = true`` (the value
  was used as is to build the model, not rounded from another: no rounding uncertainty);
* ``atol`` in ``[model.A]`` (optional): the accuracy of the entries when it is not the printed precision (e.g. a
  numerical linearization);
* published values with their sources: ``[[published]]`` tables (or ``[values.<key>]`` tables with a ``kind``),
  each with ``kind`` (one of :data:`KINDS`), ``value``, ``unit``, ``source``, optional ``mode``, ``entry``,
  ``matrix``, ``atol``/``rtol`` (default: half a unit in the last printed digit) and ``erratum``.

A ``.mat`` file holds ``A`` and optionally ``B``, ``C``, ``D``, ``states``, ``state_units``, ``inputs``,
``input_units``, ``outputs``, ``output_units`` (cell arrays or character matrices), ``title``, ``source``,
``units``, ``velocity_terms``, ``rotor_rotation``, trim scalars ``theta0``, ``phi0`` [rad], ``U0``, ``V0``,
``W0``, ``g`` [units of the declared unit system] (``exact``: a cell array naming the exact ones) and ``atol``
(accuracy of the entries of A and B), ``errata_checks`` and ``errata_reasons`` (cell arrays: recorded findings).

The code lives in :mod:`analysis.io`; this module keeps the model-file API under its
former name. The command line moved to ``python -m analysis check | export-proof | export-planted``.

Every malformed input raises :class:`analysis.data.DataError` naming the file and the field.
"""

from .io.load import load_model
from .io.mat import MAT_READ_TIMEOUT, load_mat, write_mat
from .io.modelfile import (
                           ACCURACY_RULES,
                           FILE_NAME_RULE,
                           KINDS,
                           MAX_MAGNITUDE,
                           MAX_SPEED,
                           PublishedValue,
                           check_file_name,
                           check_id_word,
                           half_ulp,
                           parse_model,
                           printed_accuracy,
)
from .io.writer import dump_toml, write_toml
from .states import rigid_and_extra
from .units import UNIT_SYSTEMS

__all__ = ["KINDS", "UNIT_SYSTEMS", "MAX_MAGNITUDE", "MAX_SPEED", "FILE_NAME_RULE", "MAT_READ_TIMEOUT",
           "PublishedValue", "parse_model", "load_model", "load_mat", "check_file_name", "check_id_word",
           "write_toml", "write_mat", "dump_toml", "half_ulp", "printed_accuracy", "ACCURACY_RULES",
           "rigid_and_extra"]
