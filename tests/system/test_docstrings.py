"""Docstrings of the public callables: numpydoc Parameters and Returns, checked from the source.

The counter is ``benchmarks/doc_coverage.py`` (AST only, nothing imported). A module listed in :data:`MODULES` must
keep every public callable complete: a ``Parameters`` section listing every argument with its type (unless it takes
none) and no name that is not an argument, and a ``Returns`` (or ``Yields``) section (unless it returns nothing).
Add a module here once its docstrings are complete.
"""

import importlib.util
import sys
import textwrap
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
_spec = importlib.util.spec_from_file_location("doc_coverage", ROOT / "benchmarks" / "doc_coverage.py")
doc_coverage = importlib.util.module_from_spec(_spec)
sys.modules["doc_coverage"] = doc_coverage  # dataclasses look their module up while the file executes
_spec.loader.exec_module(doc_coverage)

#: Modules whose public callables are documented completely. (``analysis.base.units`` keeps one-line docstrings for
#: its converters, which ``tests/base/test_units.py`` asks for; its module docstring states their convention.)
MODULES = [
    "analysis.base.states",
    "analysis.present.settables",
    "analysis.present.setsections",
    "analysis.present.reviewsections",
    "analysis.base.config",
    "analysis.base.tolerances",
    "analysis.base.checks",
    "analysis.io.records",
    "analysis.io.modelfile",
    "analysis.io.inputs",
    "analysis.review.sections.controls",
    "analysis.io.mat",
    "analysis.io.writer",
    "analysis.io.load",
    "analysis.numerics.modes",
    "analysis.numerics.linearize",
    "analysis.numerics.newton",
    "analysis.numerics.controllability",
    "analysis.numerics.stepstudy",
    "analysis.helicopter.sanity",
    "analysis.helicopter.xcell.params",
    "analysis.helicopter.xcell.rotor",
    "analysis.helicopter.xcell.model",
    "analysis.helicopter.rigidbody",
    "analysis.io.printed",
    "analysis.numerics.reduction",
    "analysis.helicopter.trim.problems",
    "analysis.helicopter.trim.assembly",
    "analysis.helicopter.trim.solve",
    "analysis.helicopter.trim.sweeps",
    "analysis.helicopter.trim.studies",
    "analysis.helicopter.linmodel",
    "analysis.helicopter.linstudies",
    "analysis.present.lintables",
    "analysis.helicopter.dimensional",
    "analysis.helicopter.hover_case",
    "analysis.helicopter.hover_studies",
    "analysis.helicopter.derivatives",
    "analysis.helicopter.derivstudies",
    "analysis.helicopter.af25bstudies",
    "analysis.present.af25bfigures",
    "analysis.helicopter.r50studies",
    "analysis.present.r50figures",
    "analysis.review.trimfit",
    "analysis.requirements.format",
    "analysis.requirements.evaluate",
    "analysis.requirements.model",
    "analysis.requirements.command",
    "analysis.review.entries",
    "analysis.review.inference",
    "analysis.review.sections.structure",
    "analysis.review.sections.context",
    "analysis.review.sections.trim",
    "analysis.review.sections.sanity",
    "analysis.review.sections.signs",
    "analysis.review.sections.modes",
    "analysis.review.sections.coupling",
    "analysis.review.sections.published",
    "analysis.review.sections.run",
    "analysis.review.file",
    "analysis.review.batch",
    "analysis.review.workers",
    "analysis.review.progress",
    "analysis.review.cluster",
    "analysis.present.compliance",
    "analysis.present.display",
    "analysis.present.docmeta",
    "analysis.present.svgids",
    "analysis.pipeline.proofmodels",
    "analysis.cli",
    "analysis.pipeline.diff",
    "analysis.pipeline.execute",
    "analysis.pipeline.junit",
    "analysis.pipeline.mathfont",
    "analysis.pipeline.modelnames",
    "analysis.pipeline.regress",
    "analysis.present.page",
    "analysis.pipeline.standalone",
    "analysis.pipeline.verdict",
]


@pytest.mark.parametrize("module", MODULES)
def test_public_callables_documented(module):
    path = doc_coverage.module_path(module)
    assert path.exists(), f"{module}: no file {path}"
    found = doc_coverage.module_callables(path)
    missing = [f"{c.name} (line {c.lineno}): {'; '.join(c.lacks())}" for c in found if not c.complete]
    assert not missing, f"{module}: public callables without complete numpydoc sections:\n  " + "\n  ".join(missing)


def _callables(tmp_path, source):
    f = tmp_path / "synthetic.py"
    f.write_text(textwrap.dedent(source))
    return {c.name: c for c in doc_coverage.module_callables(f)}


def test_counter_finds_missing_sections(tmp_path):
    found = _callables(tmp_path, '''
        __all__ = ["bare", "no_returns", "partial", "good", "nothing", "stale", "Record", "Thing"]

        def bare(x, y=1.0):
            """Summary only."""
            return x + y

        def no_returns(V):
            """Parameters only.

            Parameters
            ----------
            V : float
                Speed [m/s].
            """
            return 2 * V

        def partial(a, b):
            """One argument listed.

            Parameters
            ----------
            a : float
                First [-].

            Returns
            -------
            float
                Sum [-].
            """
            return a + b

        def good(a, *, b=0.0):
            """Complete.

            Parameters
            ----------
            a, b : float
                Terms [-].

            Returns
            -------
            float
                Their sum [-].
            """
            return a + b

        def nothing():
            """No arguments and no value: nothing to document."""

        def stale(a):
            """Documents an argument it no longer has.

            Parameters
            ----------
            a, old : float
                Terms [-].
            """

        def _private(x):
            return x

        from dataclasses import dataclass

        @dataclass
        class Record:
            """A record; its fields are its constructor's arguments."""

            speed: float

        class Thing:
            """A class with methods.

            Parameters
            ----------
            n : int
                Count.
            """

            def __init__(self, n):
                self.n = n

            def twice(self):
                """Two times n."""
                return 2 * self.n

            @property
            def half(self):
                return self.n / 2

            def _hidden(self):
                return 0
    ''')
    assert set(found) == {"bare", "no_returns", "partial", "good", "nothing", "stale", "Record", "Thing",
                          "Thing.twice"}
    assert not found["stale"].complete and found["stale"].unknown_args == ["old"]
    assert not found["bare"].complete and found["bare"].lacks()[:2] == ["Parameters", "Returns"]
    assert not found["no_returns"].complete and found["no_returns"].lacks() == ["Returns"]
    assert not found["partial"].complete and found["partial"].missing_args == ["b"]
    assert found["good"].complete and found["nothing"].complete
    assert not found["Record"].complete and found["Record"].args == ["speed"]
    assert found["Thing"].complete and found["Thing"].args == ["n"]
    assert not found["Thing.twice"].complete and found["Thing.twice"].lacks() == ["Returns"]


def test_counter_reads_attributes_of_records_and_units(tmp_path):
    found = _callables(tmp_path, '''
        __all__ = ["Record", "speed"]
        from dataclasses import dataclass

        @dataclass
        class Record:
            """A record.

            Attributes
            ----------
            speed : float
                Airspeed.
            """

            speed: float

        def speed(x):
            """Raises without saying so.

            Parameters
            ----------
            x : float
                Speed [m/s].
            """
            if x < 0:
                raise ValueError("negative")
    ''')
    assert found["Record"].complete and found["Record"].unitless_args == ["speed"]
    assert found["speed"].complete and not found["speed"].has_raises and found["speed"].lacks() == ["Raises"]
