"""Docstrings of the public callables: numpydoc Parameters and Returns, checked from the source.

The counter is ``benchmarks/doc_coverage.py`` (AST only, nothing imported). Every module of the package keeps every
public callable complete: a ``Parameters`` section listing every argument with its type (unless it takes none) and
no name that is not an argument, and a ``Returns`` (or ``Yields``) section (unless it returns nothing); a new module
is checked without being listed. The modules not there yet are in :data:`INCOMPLETE`, with a count that may only fall.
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

#: Modules not yet documented completely, with how many of their public callables lack a section: the count may only
#: fall (lower it when you complete one; remove the module when it reaches 0). Every other module of the package,
#: a new one included, must keep every public callable complete. (``analysis.base.units`` keeps one-line docstrings
#: for its converters, which ``tests/base/test_units.py`` asks for; its module docstring states their convention.)
INCOMPLETE = {
    "analysis.base.units": 10,
    "analysis.helicopter.hover_equilibrium": 1,
    "analysis.helicopter.modepairs": 1,
    "analysis.helicopter.trim.starts": 3,
    "analysis.helicopter.trim.turns": 1,
    "analysis.helicopter.turnterms": 1,
    "analysis.helicopter.xcell.components": 7,
    "analysis.helicopter.xcell.limits": 1,
    "analysis.numerics.heave": 2,
    "analysis.numerics.responses": 8,
    "analysis.pipeline.assemble": 9,
    "analysis.pipeline.codeshare": 2,
    "analysis.pipeline.manifest": 1,
    "analysis.pipeline.numbering": 1,
    "analysis.pipeline.pdfmeta": 2,
    "analysis.pipeline.render": 9,
    "analysis.pipeline.slimsvg": 1,
    "analysis.pipeline.summary": 8,
    "analysis.present.trimtables": 2,
    "analysis.requirements.aircraft": 2,
    "analysis.review.eulerform": 1,
    "analysis.review.power.fast": 3,
    "analysis.review.power.planting": 5,
    "analysis.review.power.result": 7,
    "analysis.review.power.study": 1,
    "analysis.review.sections.responses": 4,
    "analysis.review.sets": 11,
}
#: Every module of the package but the chapters it ships (analysis/sources/: links to chapters/, not an API).
MODULES = [m for m in doc_coverage.all_modules() if not m.startswith("analysis.sources")]


def _missing(module: str) -> list[str]:
    path = doc_coverage.module_path(module)
    assert path.exists(), f"{module}: no file {path}"
    found = doc_coverage.module_callables(path)
    return [f"{c.name} (line {c.lineno}): {'; '.join(c.lacks())}" for c in found if not c.complete]


@pytest.mark.parametrize("module", MODULES)
def test_public_callables_documented(module):
    missing = _missing(module)
    allowed = INCOMPLETE.get(module, 0)
    assert len(missing) <= allowed, (f"{module}: public callables without complete numpydoc sections (at most "
                                     f"{allowed} known):\n  " + "\n  ".join(missing))
    assert not (allowed and len(missing) < allowed), (f"{module}: {len(missing)} callables lack a section, fewer "
                                                      f"than {allowed}: lower its count in INCOMPLETE")


def test_every_module_is_checked():
    assert len(MODULES) > 100 and "analysis.review.sets" in MODULES and not set(INCOMPLETE) - set(MODULES)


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
