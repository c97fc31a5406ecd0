"""Presentation helpers for chapters: numbered figures, tables and matrices (no physics here)."""

from __future__ import annotations

import html
import io
import re
from typing import Sequence

import matplotlib
import numpy as np

__all__ = ["figure", "table", "matrix", "matrix_labels", "md", "html_block", "new_figure", "drawn", "joined",
           "s_plane", "fmt", "prefix_svg_ids", "STYLE", "Markup", "user_text", "user_text_columns", "mpl_text"]

#: Matplotlib settings for reproducible, readable SVG figures (text as SVG text, not glyph outlines: a tenth of the
#: nodes for the PDF renderer to draw; fixed hash salt, no dates).
STYLE = {
    "svg.fonttype": "none",
    "svg.hashsalt": "rotorstab",
    "figure.figsize": (6.4, 4.0),
    "axes.grid": True,
    "grid.alpha": 0.3,
    "font.size": 9,
    "legend.fontsize": 8,
}

_LABEL = re.compile(r"^(fig|tab|eq|sec)-[A-Za-z0-9_.-]+$")


def _check_label(label: str, kind: str) -> str:
    if not _LABEL.match(label) or not label.startswith(kind + "-"):
        raise ValueError(f"label {label!r} must look like '{kind}-some-name'")
    return label


def new_figure(nrows: int = 1, ncols: int = 1, **kwargs):
    """A matplotlib figure and axes, with the project's style, not registered with pyplot (so never shown twice).

    Parameters
    ----------
    nrows, ncols : int
        Grid of axes.
    **kwargs : dict
        ``figsize`` [in] (default ``STYLE["figure.figsize"]``); the rest passed to ``Figure.subplots``.

    Returns
    -------
    fig, ax : Figure, Axes or array of Axes
        The figure (constrained layout) and its axes (one Axes for a 1 x 1 grid).
    """
    from matplotlib.figure import Figure

    with matplotlib.rc_context(STYLE):
        fig = Figure(figsize=kwargs.pop("figsize", STYLE["figure.figsize"]), layout="constrained")
        axes = fig.subplots(nrows, ncols, **kwargs)
    return fig, axes


def drawn(plot, *args, nrows: int = 1, ncols: int = 1, figsize=None):
    """A new figure (:func:`new_figure`) with ``plot(axes, *args)`` drawn on its axes, for :func:`figure`.

    Parameters
    ----------
    plot : callable
        ``plot(axes, *args)``: draws on the Axes (or the array of Axes of a grid).
    *args : object
        The plot's further arguments, in order.
    nrows, ncols : int
        Grid of axes.
    figsize : tuple of float, optional
        ``(width, height)`` [in]; by default ``STYLE["figure.figsize"]``.

    Returns
    -------
    matplotlib.figure.Figure
        The figure.
    """
    fig, axes = new_figure(nrows, ncols, **({} if figsize is None else {"figsize": figsize}))
    plot(axes, *args)
    return fig


def joined(values, spec: str = ".4g") -> str:
    """Numbers as one comma-separated text, ``"1.00, 2.50"``, each with ``spec``.

    Parameters
    ----------
    values : iterable of float
        The numbers [any unit].
    spec : str
        The format of each.

    Returns
    -------
    str
        ``", ".join(format(v, spec) for v in values)``.
    """
    return ", ".join(f"{v:{spec}}" for v in values)


def fmt(value, spec: str = ".4g") -> str:
    """Format a table cell: numbers with ``spec``, complex as ``a ± bj``, nan as a dash, text as is.

    Parameters
    ----------
    value : Any
        A bool, number (real or complex) [any unit], or anything else.
    spec : str
        Format spec of the numbers (of the real and imaginary parts of a complex).

    Returns
    -------
    str
        ``yes``/``no`` for a bool; a number with U+2212 minus signs, ``–`` for nan, ``∞``/``−∞`` for infinities;
        ``str(value)`` otherwise.
    """
    if isinstance(value, (bool, np.bool_)):
        return "yes" if value else "no"
    if isinstance(value, (complex, np.complexfloating)):
        v = complex(value)
        if v.imag == 0:
            return format(v.real, spec)
        return f"{format(v.real, spec)} {'+' if v.imag >= 0 else '−'} {format(abs(v.imag), spec)}j"
    if isinstance(value, (int, float, np.integer, np.floating)):
        v = float(value)
        if np.isnan(v):
            return "–"
        if np.isinf(v):
            return "∞" if v > 0 else "−∞"
        return format(v, spec).replace("-", "−")
    return str(value)


# re-exported; the pipeline imports it without matplotlib
from analysis.present.svgids import prefix_svg_ids  # noqa: E402


class Markup(str):
    """Text that is already safe HTML: :func:`table` and :func:`matrix` insert it without escaping."""


def user_text(text) -> Markup:
    """User input (a model file's title, names, sources) as safe HTML for the report.

    Escapes ``<``, ``>``, ``&`` and quotes, and puts every ``$`` in its own ``<samp>`` element, which the report's
    LaTeX rendering skips, so a ``$`` can never open an equation. Markdown is never applied to the result (emit it
    with :func:`html_block`, :func:`table` or :func:`matrix`, not :func:`md`), so markdown specials stay literal.

    Parameters
    ----------
    text : Any
        The text (converted with ``str``).

    Returns
    -------
    Markup
        The escaped text.
    """
    esc = html.escape(str(text), quote=True)
    return Markup(esc.replace("$", '<samp class="dollar">$</samp>'))


def user_text_columns(rows, columns: Sequence[str], names: Sequence[str]) -> list[list]:
    """Table rows with :func:`user_text` applied to the cells of the named columns (the model file's own text).

    Parameters
    ----------
    rows : iterable of sequences
        The rows of a table with ``columns``.
    columns : sequence of str
        Its column headers.
    names : sequence of str
        The headers of the columns that hold user input (names, units, sources).

    Returns
    -------
    list of list
        The rows, those cells escaped (:class:`Markup`), the others as they are.

    Raises
    ------
    ValueError
        For a name that is not a column.
    """
    which = {list(columns).index(n) for n in names}
    return [[user_text(c) if i in which else c for i, c in enumerate(r)] for r in rows]


def mpl_text(text) -> str:
    """User input for a matplotlib label: ``$`` escaped so it is not read as mathtext.

    Parameters
    ----------
    text : Any
        The text (converted with ``str``).

    Returns
    -------
    str
        The text with every ``$`` as ``\\$``.
    """
    return str(text).replace("$", r"\$")


def _cell(v, spec) -> str:
    return str(v) if isinstance(v, Markup) else html.escape(fmt(v, spec))


class _Html:
    def __init__(self, body: str):
        self.body = body

    def _repr_html_(self) -> str:
        return self.body

    def __repr__(self) -> str:  # the notebook's text/plain: the same on every run (the default shows an address)
        return f"<HTML block, {len(self.body)} characters>"


def figure(fig, label: str, caption: str) -> _Html:
    """A numbered figure: the matplotlib figure as inline SVG with its caption.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
        The figure (closed in pyplot after it is drawn).
    label : str
        ``fig-<name>``; cross-reference it in markdown as ``<a href="#fig-<name>"></a>``.
    caption : str
        Caption text (HTML allowed).

    Returns
    -------
    object
        A displayable block (``_repr_html_``): ``<figure>`` with the SVG (its ids prefixed by the label) and the
        caption.

    Raises
    ------
    ValueError
        When the label does not look like ``fig-<name>``.
    """
    _check_label(label, "fig")
    buf = io.StringIO()
    # the label salts the SVG's internal ids, so two figures inlined in one report never share an id
    with matplotlib.rc_context({**STYLE, "svg.hashsalt": label}):
        fig.savefig(buf, format="svg", metadata={"Date": None, "Creator": None})
    try:  # a pyplot figure would otherwise be displayed a second time by the inline backend
        import matplotlib.pyplot as plt

        plt.close(fig)
    except Exception:  # pragma: no cover
        pass
    svg = buf.getvalue()
    svg = prefix_svg_ids(svg[svg.index("<svg"):], label)
    return _Html(f'<figure class="numbered" id="{label}"><div class="fig-body">{svg}</div>'
                 f'<figcaption>{caption}</figcaption></figure>')


def table(rows: Sequence[Sequence], columns: Sequence[str], label: str, caption: str, *,
          spec: str | Sequence[str] = ".4g", row_ids: Sequence[str] | None = None) -> _Html:
    """A numbered table.

    Parameters
    ----------
    rows : sequence of sequences
        Cell values (numbers are formatted with ``spec``).
    columns : sequence of str
        Column headers, each with its unit, e.g. ``"ω_n [rad/s]"``.
    label : str
        ``tab-<name>``.
    caption : str
        Caption (HTML allowed).
    spec : str or sequence of str
        Number format, one for all columns or one per column.
    row_ids : sequence of str, optional
        HTML ids of the rows (anchors).

    Returns
    -------
    object
        A displayable block (``_repr_html_``): the ``<table>`` with its caption; :class:`Markup` cells inserted as
        they are, other text escaped.

    Raises
    ------
    ValueError
        When the label does not look like ``tab-<name>``, or the formats or a row do not match the columns.
    """
    _check_label(label, "tab")
    specs = [spec] * len(columns) if isinstance(spec, str) else list(spec)
    if len(specs) != len(columns):
        raise ValueError(f"{len(specs)} formats for {len(columns)} columns")
    head = "".join(f'<th scope="col">{_cell(c, "")}</th>' for c in columns)
    body = []
    for k, r in enumerate(rows):
        if len(r) != len(columns):
            raise ValueError(f"table {label}: row {k} has {len(r)} cells, expected {len(columns)}")
        rid = f' id="{html.escape(row_ids[k])}"' if row_ids else ""
        cells = "".join(
            f'<td class="{"num" if isinstance(v, (int, float, complex, np.number)) else "txt"}">'
            f"{_cell(v, s)}</td>" for v, s in zip(r, specs))
        body.append(f"<tr{rid}>{cells}</tr>")
    return _Html(f'<table class="numbered data" id="{label}"><caption>{caption}</caption>'
                 f"<thead><tr>{head}</tr></thead><tbody>{''.join(body)}</tbody></table>")


def matrix_labels(model) -> tuple[list[str], list[str], list[str]]:
    """Row labels ``d<x>/dt [unit/s]``, state labels ``<x> [unit]`` and input labels of a published linear model.

    Parameters
    ----------
    model : analysis.io.LinearModel
        The model (its states, inputs and their units).

    Returns
    -------
    rows, cols, inputs : list of str
        One label per state (rows and columns) and per input.
    """
    rows = [f"d{s}/dt [{u}/s]" for s, u in zip(model.states, model.state_units)]
    cols = [f"{s} [{u}]" for s, u in zip(model.states, model.state_units)]
    return rows, cols, [f"{s} [{u}]" for s, u in zip(model.inputs, model.input_units)]


def matrix(M, row_labels: Sequence[str], col_labels: Sequence[str], label: str, caption: str, *,
           spec: str = ".4f", blocks: tuple[int, int] | None = None, highlight=None) -> _Html:
    """A numbered table showing a matrix with labelled rows and columns.

    Parameters
    ----------
    M : array_like, shape (n, m)
        The matrix [units of its rows and columns, given in the labels].
    row_labels, col_labels : sequence of str
        Row and column labels (e.g. state derivatives and states, with units).
    label, caption : str
        As for :func:`table`.
    spec : str
        Number format.
    blocks : (int, int), optional
        Row and column index after which a block separator is drawn (the partition of eq. 3.9).
    highlight : array_like of bool, optional
        Entries to emphasise (e.g. gravity and kinematic terms) [-], shape of ``M``.

    Returns
    -------
    object
        A displayable block (``_repr_html_``): the ``<table>``.

    Raises
    ------
    ValueError
        When the label does not look like ``tab-<name>`` or the labels do not match the shape of ``M``.
    """
    _check_label(label, "tab")
    M = np.asarray(M)
    if M.shape != (len(row_labels), len(col_labels)):
        raise ValueError(f"matrix {label}: shape {M.shape} does not match {len(row_labels)} x {len(col_labels)} labels")
    hl = np.zeros(M.shape, bool) if highlight is None else np.asarray(highlight, bool)
    head = "<td></td>" + "".join(  # the corner holds no header: an empty header cell means nothing to a reader
        f'<th scope="col" class="{"blk" if blocks and j == blocks[1] else ""}">{_cell(c, "")}</th>'
        for j, c in enumerate(col_labels))
    body = []
    for i, rl in enumerate(row_labels):
        cls = ' class="blk-row"' if blocks and i == blocks[0] else ""
        cells = "".join(
            f'<td class="num{" blk" if blocks and j == blocks[1] else ""}{" hl" if hl[i, j] else ""}">'
            f"{html.escape(fmt(M[i, j], spec))}</td>" for j in range(M.shape[1]))
        body.append(f'<tr{cls}><th scope="row">{_cell(rl, "")}</th>{cells}</tr>')
    return _Html(f'<table class="numbered matrix" id="{label}"><caption>{caption}</caption>'
                 f"<thead><tr>{head}</tr></thead><tbody>{''.join(body)}</tbody></table>")


def html_block(body: str) -> _Html:
    """Raw HTML output of a cell (e.g. a heading holding :func:`user_text`); nothing is escaped here.

    Parameters
    ----------
    body : str
        The HTML.

    Returns
    -------
    object
        A displayable block (``_repr_html_`` returns ``body``).
    """
    return _Html(body)


def md(text: str):
    """Narrative with computed numbers: Markdown rendered in the report like a markdown cell.

    Parameters
    ----------
    text : str
        Markdown (LaTeX math allowed).

    Returns
    -------
    IPython.display.Markdown
        The displayable text.
    """
    from IPython.display import Markdown

    return Markdown(text)


def s_plane(ax, legend: bool = True) -> None:
    """Label an eigenvalue plot: imaginary axis marked, axes with units, legend if any artist is labelled.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        The axes of the plot.
    legend : bool
        Add a legend when an artist is labelled.
    """
    ax.axvline(0, color="k", lw=0.6)
    ax.set_xlabel("real part [1/s]")
    ax.set_ylabel("imaginary part [rad/s]")
    if legend and ax.get_legend_handles_labels()[0]:
        ax.legend()
