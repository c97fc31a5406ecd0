"""The chapter executor (analysis.pipeline.execute): the environment it sets is restored, and a chapter's progress
lines (analysis.review.progress.Steps) reach the build's stderr and never the notebook."""

import json
import os
from pathlib import Path

import pytest

from analysis.pipeline import standalone
from analysis.pipeline.execute import CHAPTER_ID_ENV, CHAPTER_MODEL_ENV, chapter_env, execute_chapter, scoped_environ
from analysis.review.progress import PROGRESS_ENV, PROGRESS_SECONDS_ENV, Steps, steps

ROOT = Path(__file__).resolve().parents[2]


def test_scoped_environ_sets_removes_and_restores_however_the_block_ends(monkeypatch):
    monkeypatch.setenv("RS_T_KEEP", "old")
    monkeypatch.delenv("RS_T_NEW", raising=False)
    with pytest.raises(ValueError):
        with scoped_environ({"RS_T_KEEP": None, "RS_T_NEW": "x"}):
            assert "RS_T_KEEP" not in os.environ and os.environ["RS_T_NEW"] == "x"
            raise ValueError
    assert os.environ["RS_T_KEEP"] == "old" and "RS_T_NEW" not in os.environ
    with chapter_env(Path("m.toml"), None):
        assert os.environ[CHAPTER_MODEL_ENV] == "m.toml" and CHAPTER_ID_ENV not in os.environ


def test_standalone_restores_the_chapter_environment(tmp_path, monkeypatch):
    """make review's entry point called in-process once left ROTORSTAB_MODEL and ROTORSTAB_CHAPTER_ID set."""
    monkeypatch.delenv(CHAPTER_MODEL_ENV, raising=False)
    monkeypatch.setenv(CHAPTER_ID_ENV, "before")
    p = tmp_path / "m.toml"
    p.write_text((ROOT / "analysis" / "data" / "r50_hover.toml").read_text())
    seen = {}

    def fake(argv):
        seen.update(model=os.environ.get(CHAPTER_MODEL_ENV), chapter=os.environ.get(CHAPTER_ID_ENV))
        return 1

    monkeypatch.setattr(standalone.execute, "main", fake)
    assert standalone.main([str(p), "--out-root", str(tmp_path / "review")]) == 1
    assert seen == {"model": str(p), "chapter": "review_m"}
    assert CHAPTER_MODEL_ENV not in os.environ and os.environ[CHAPTER_ID_ENV] == "before"


class Clock:
    def __init__(self):
        self.t = 0.0

    def __call__(self):
        return self.t


def test_steps_write_at_most_one_line_every_so_many_seconds_and_a_last_one():
    clock, lines = Clock(), []
    with Steps("check power", 10, "planted errors", every=5, write=lines.append, clock=clock) as st:
        for t in (1, 2, 6, 7, 8, 12, 13, 14, 15, 16):
            clock.t = t
            st.advance()
    assert lines == ["check power: 3/10 planted errors, 0.5/s, 14 s left",
                     "check power: 6/10 planted errors, 0.5/s, 8 s left",
                     "check power: 10/10 planted errors in 16 s, 0.625/s"], lines


def test_steps_are_silent_when_the_work_is_short_or_nobody_listens(monkeypatch):
    clock, lines = Clock(), []
    with Steps("check power", 3, "planted errors", every=5, write=lines.append, clock=clock) as st:
        for t in (1, 2, 4.9):
            clock.t = t
            st.advance()
    assert lines == []
    monkeypatch.delenv(PROGRESS_ENV, raising=False)
    assert list(steps([1, 2], "set members", "reviewed", every=0)) == [1, 2]  # no file: nothing written anywhere


def test_steps_append_to_the_progress_file(tmp_path, monkeypatch):
    monkeypatch.setenv(PROGRESS_ENV, str(tmp_path / "p.txt"))
    monkeypatch.setenv(PROGRESS_SECONDS_ENV, "0")
    assert list(steps("abc", "set members", "reviewed")) == ["a", "b", "c"]
    text = (tmp_path / "p.txt").read_text().splitlines()
    assert text[:2] == ["set members: 1/3 reviewed, " + text[0].split(", ", 1)[1], text[1]]
    assert len(text) == 3 and text[-1].startswith("set members: 3/3 reviewed in "), text


#: A tiny chapter that runs check power (the R50's 4 states) and a set-members loop, printing a line of its own.
POWER = '''# %%
from analysis.base.checks import CheckLog
from analysis.io import load_model
from analysis.review import check_power, control_power
from analysis.review.progress import steps
model = load_model({model!r})
power = check_power(model)
control_power(model)
for m in steps(range(3), "set members", "reviewed"):
    print("member", m)
log = CheckLog("tiny_power")
log.compare("one", "one [-]", 1.0, 1.0, source="by definition", atol=1e-12)
log.save()
pass
'''


def _outputs(nb: Path) -> str:
    return json.dumps([c.get("outputs") for c in json.loads(nb.read_text())["cells"]])


def test_progress_reaches_stderr_and_never_the_notebook(tmp_path, monkeypatch, capsys):
    """The chapter's kernel writes its progress to the file the executor names; the executor prints it on its
    stderr as [chapter] lines. The cells' outputs are byte-identical to those of a run with the progress off."""
    src = tmp_path / "chapters" / "01_tiny_power.py"
    src.parent.mkdir()
    src.write_text(POWER.format(model=str(ROOT / "analysis" / "data" / "r50_hover.toml")))
    monkeypatch.setenv(PROGRESS_SECONDS_ENV, "0")  # a line per step
    on = tmp_path / "on" / "01_tiny_power.ipynb"
    execute_chapter(src, on)
    err = capsys.readouterr().err
    lines = [x for x in err.splitlines() if x.startswith("[tiny_power] ")]
    assert any(x.startswith("[tiny_power] check power: 1/") and "planted errors" in x and "left" in x
               for x in lines), err
    assert any(x.startswith("[tiny_power] check power: ") and " in " in x for x in lines), err  # the last line
    assert "[tiny_power] set members: 1/3 reviewed, " in err and "[tiny_power] set members: 3/3 reviewed in " in err
    outputs = _outputs(on)
    assert "planted errors" not in outputs and "reviewed" not in outputs and "member 2" in outputs, outputs
    monkeypatch.setenv(PROGRESS_SECONDS_ENV, "3600")  # progress off: nothing is that long
    off = tmp_path / "off" / "01_tiny_power.ipynb"
    execute_chapter(src, off)
    assert "[tiny_power]" not in capsys.readouterr().err
    assert _outputs(off) == outputs  # byte for byte (the cells' metadata carry their execution times)
    assert PROGRESS_ENV not in os.environ
