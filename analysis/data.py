"""Reading the project's data files: published linear models and reference values, with their sources.

The records and the reader live in :mod:`analysis.io`; this module is the project's data API under its
established name.
"""

from .io.load import load_linear_model
from .io.records import (DATA_DIR, DEPS_OUT_ENV, DataError, LinearModel, PrintedFloat, Published, data_path,
                         finite_number, load_toml, matrix_field, published_values, record_dependency)

__all__ = ["DATA_DIR", "DataError", "Published", "LinearModel", "data_path", "load_toml", "load_linear_model",
           "published_values", "matrix_field", "PrintedFloat", "record_dependency", "DEPS_OUT_ENV", "finite_number"]
