"""The review chapter: one source, executed per model file like any chapter; user text cannot inject markup or
math; a malformed model file stops the chapter with the file and field named."""

import json
import re
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
SOURCE = ROOT / "chapters" / "model_review.py"

#: A model whose title, names and sources hold markup, ampersands, quotes, dollar signs and markdown specials.
NASTY = """title = "Evil <script>alert('x')</script> & \\"quotes\\" $x^2$ costs $5, **bold** [link](http://x) # h"
source = "Ref. <b>1</b> & $\\\\alpha$ 'q'"
units = "ft-slug"

[model]
states = ["u", "w", "q", "theta", "fl$ap<i>"]
state_units = ["ft/s", "ft/s", "rad/s", "rad", "rad & $"]
inputs = ["d<script>$"]
input_units = ["-"]

[model.A]
source = "eq. <i>9</i> $a$"
rows = [
    [-0.0553, 0.0039, 1.413, -32.1731, 0.5],
    [-0.0027, -0.5727, -0.0236, -0.2358, 0.0],
    [0.2373, 0.002, -6.9424, 0.0, 2.0],
    [0.0, 0.0, 1.0, 0.0, 0.0],
    [0.0, 0.0, -1.0, 0.0, -8.0],
]

[model.B]
source = "eq. $b$ <script>"
rows = [[11.2579], [0.0698], [-38.6267], [0.0], [1.0]]

[[published]]
kind = "mode"
value = "heave"
source = "text <script>alert(1)</script> $y$"
quantity = "heave & $ <em>"
"""


#: NASTY with a planted error (the gravity term du/dtheta shifted by a decimal) and a declared g whose source holds
#: markup: the model of the planted review (tests/conftest.py).
PLANTED = NASTY.replace("[-0.0553, 0.0039, 1.413, -32.1731, 0.5]", "[-0.0553, 0.0039, 1.413, -3.21731, 0.5]") + \
    '\n[trim.g]\nvalue = 32.174\nunit = "ft/s^2"\nsource = "trim table & <u>T</u>"\n'
# the planted review is shared with test_summary: one worker runs both modules
pytestmark = pytest.mark.xdist_group("planted_review")


def run(model: Path, out: Path, chapter_id: str | None = None):
    from analysis.pipeline.execute import chapter_env, execute_chapter

    with chapter_env(model, chapter_id or None):
        return execute_chapter(SOURCE, out)


def test_review_source_is_executed_per_model_file_only(tmp_path):
    """The build's chapter list (the Makefile's CHAPTER_SRC) takes the textbook chapters and not the review or set
    source: with no model file `make report` executes the textbook chapters alone; with one, model_review.py once."""
    empty, models = tmp_path / "empty", tmp_path / "models"
    empty.mkdir()
    models.mkdir()
    (models / "m.toml").write_text(NASTY)

    def executed(model_dir):
        r = subprocess.run(["make", "-n", "-C", str(ROOT), f"B={tmp_path / 'b'}", f"MODELS={model_dir}",
                            f"CRITERIA={empty}", "report"], capture_output=True, text=True, timeout=120)
        assert r.returncode == 0, r.stdout + r.stderr
        return re.findall(r"-m analysis execute (\S+)", r.stdout)

    textbook = [f"chapters/{p.name}" for p in sorted((ROOT / "chapters").glob("[0-9]*.py"))]
    assert textbook and executed(empty) == textbook
    assert executed(models) == textbook + ["chapters/model_review.py"]


def test_hostile_model_escaped_in_the_report(planted_review):
    """The planted review of the NASTY model: its text never becomes markup or math, and it fails only the checks
    that name the planted entry."""
    pr = planted_review
    checks = json.loads(pr.notebook.with_name("01_review_planted.checks.json").read_text())
    assert checks["chapter"] == "review_planted"  # review_<output name>, from make review
    fails = [c for c in checks["checks"] if c["verdict"] == "fail"]
    assert pr.counts["fail"] == len(fails) > 0
    assert all(c["entries"] == [["u", "theta"]] for c in fails), [(c["id"], c.get("entries")) for c in fails]
    deps = pr.notebook.with_name("01_review_planted.d").read_text()
    assert "planted.toml" in deps  # the model file is a build dependency of its chapter
    page = pr.page
    body = page[page.index('id="sec-review_planted"'):page.index("</main>")]  # the page's own script follows
    assert "<script" not in body and "<b>1</b>" not in body and "<i>" not in body and "<em>" not in body
    assert "<u>T</u>" not in body
    assert "<strong>bold" not in body and 'href="http://x"' not in body
    assert "&lt;script&gt;alert(" in body
    # every $ of the file stays a character: the math in the chapter is the chapter's own narrative only
    own = len(re.findall(r"(?<![\\$])\$([^$]+?)(?<!\\)\$", SOURCE.read_text().split("log.save()")[0]))
    assert body.count('<samp class="dollar">$</samp>') >= 10
    assert len(re.findall(r'class="math"', body)) <= own


def test_chapter_id_from_environment(tmp_path):
    model = tmp_path / "m.toml"
    model.write_text(NASTY)
    run(model, tmp_path / "90_review_x.ipynb", chapter_id="review_custom")
    assert json.loads((tmp_path / "90_review_x.checks.json").read_text())["chapter"] == "review_custom"


def test_malformed_model_stops_the_chapter(tmp_path):
    model = tmp_path / "bad.toml"
    model.write_text(NASTY.replace('state_units = ["ft/s", "ft/s", "rad/s", "rad", "rad & $"]',
                                   'state_units = ["ft/s", "ft/s", "rad/s", "rad"]'))
    out = tmp_path / "90_review_bad.ipynb"
    with pytest.raises(RuntimeError, match=r"model\.state_units' must have 5 entries") as err:
        run(model, out)
    assert str(model) in str(err.value)
    assert not out.exists()  # no partial chapter
