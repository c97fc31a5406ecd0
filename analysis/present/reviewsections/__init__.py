"""The model review chapter's sections as displayable tables, figures and notes: a chapter cell is one call."""

from analysis.present.reviewsections.file import (
    state_labels, column_blocks, heading, file_table, matrix_a, matrix_b, conversion, states_table, fit_table,
    accuracy_note, trim_rows, TRIM_COLUMNS, trim_table, sanity_table,
)
from analysis.present.reviewsections.stability import (
    sign_columns, signs_table, reduction_note, controls_table, dominance_table, paths_note, modes_table,
    modes_figure, modes_summary, compliance_table, compliance_summary, requirements_chart, criteria_table,
    coupling_table, controllability_table,
)
from analysis.present.reviewsections.responses import (
    responses_note, response_figures, response_tables, bode_figure, on_axis_tables, heave_figure, published_note,
    power_note, power_table, false_alarms, uncovered_note,
)

__all__ = ["state_labels", "column_blocks", "heading", "file_table", "matrix_a", "matrix_b", "conversion",
           "states_table", "fit_table", "accuracy_note", "trim_rows", "TRIM_COLUMNS", "trim_table", "sanity_table",
           "sign_columns", "signs_table", "reduction_note", "controls_table", "dominance_table", "paths_note",
           "modes_table", "modes_figure", "modes_summary", "compliance_table", "compliance_summary",
           "requirements_chart", "criteria_table", "coupling_table", "controllability_table", "responses_note",
           "response_figures", "response_tables", "bode_figure", "on_axis_tables", "heave_figure", "published_note",
           "power_note", "power_table", "false_alarms", "uncovered_note"]
