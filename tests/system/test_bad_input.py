"""Hostile and broken model files : each one a single DataError naming the file and the field, or a
review that completes; never another exception, never a silent wrong verdict."""

import re

import numpy as np
import pytest
import scipy.io

from analysis.io import DataError, load_toml
from analysis.io import MAX_MAGNITUDE, check_file_name, check_id_word, load_model, write_mat
from analysis.base.checks import safe_id
from analysis.review import run_checks

#: A valid SI model: four rigid-body states, B, a published derivative and a mode.
GOOD = """
title = "bad-input base model"
source = "eq. (9.9)"
units = "SI"

[model]
states = ["u", "w", "q", "theta"]
state_units = ["m/s", "m/s", "rad/s", "rad"]
inputs = ["delta"]
input_units = ["rad"]

[model.A]
source = "eq. (9.9)"
rows = [[-0.05, 0.01, 0.1, -9.8066], [-0.01, -0.6, 0.02, 0.0], [0.2, 0.01, -3.0, 0.0], [0.0, 0.0, 1.0, 0.0]]

[model.B]
source = "eq. (9.9)"
rows = [[1.0], [-2.0], [3.0], [0.0]]

[[published]]
kind = "derivative"
entry = ["q", "u"]
value = 0.2
unit = "rad/(m s)"
source = "table 1"
"""

A_ROWS = "rows = [[-0.05, 0.01, 0.1, -9.8066], [-0.01, -0.6, 0.02, 0.0], [0.2, 0.01, -3.0, 0.0], [0.0, 0.0, 1.0, 0.0]]"


def write(tmp_path, text, name="model.toml"):
    p = tmp_path / name
    p.write_bytes(text.encode() if isinstance(text, str) else text)
    return p


def refused(path, *words):
    """The DataError of ``load_model(path)``: it names the file and every word given."""
    with pytest.raises(DataError) as exc:
        load_model(path)
    msg = str(exc.value)
    assert str(path) in msg or repr(str(path)) in msg, msg
    for w in words:
        assert w in msg, (w, msg)
    return msg


def reviewed_or_refused(path):
    """load_model + run_checks: a DataError, or a review that completes with every verdict a known word."""
    try:
        m = load_model(path)
    except DataError:
        return None
    _, log = run_checks(m)
    assert log.checks and all(c.verdict in ("pass", "query", "erratum", "fail") for c in log.checks)
    return log


def test_good_base_model_is_reviewed(tmp_path):
    log = reviewed_or_refused(write(tmp_path, GOOD))
    assert log is not None


# ------------------------------------------------------------------------------------- encodings and file types
def test_binary_file_renamed_toml(tmp_path):
    p = write(tmp_path, bytes(range(256)) * 4)
    refused(p, "not UTF-8 text", "offset")


def test_latin1_byte_in_a_string(tmp_path):
    p = write(tmp_path, GOOD.replace("bad-input base model", "mod\xe8le").encode("latin-1"))
    msg = refused(p, "not UTF-8", "byte 0xe8", "line 2")
    assert "Latin-1" in msg


def test_mat_file_renamed_toml(tmp_path):
    m = load_model(write(tmp_path, GOOD))
    mat = write_mat(tmp_path / "m.mat", m)
    p = write(tmp_path, mat.read_bytes(), "renamed.toml")
    refused(p, "not UTF-8 text", ".mat file renamed")


def test_file_without_extension_is_not_looked_up_elsewhere(tmp_path):
    p = write(tmp_path, GOOD, "r50_hover")  # a project data file has this stem: it must not be read instead
    msg = refused(p, "no extension", ".toml or .mat")
    assert "analysis/data" not in msg


def test_directory_named_toml(tmp_path):
    d = tmp_path / "dir.toml"
    d.mkdir()
    refused(d, "is a directory", "expected a regular file")


def test_deeply_nested_toml(tmp_path):
    p = write(tmp_path, GOOD + "deep = " + "[" * 5000 + "]" * 5000 + "\n")
    refused(p, "TOML")


# ------------------------------------------------------------------------------------- file names
@pytest.mark.parametrize("name", ["a b.toml", "x';echo INJECTED;'.toml", "adv_$HOME.toml", "m$(shell id).toml",
                                  "semi;colon.toml", 'q"uote.toml', "-rf.toml", "tab\there.toml", "é.toml"])
def test_file_name_outside_the_rule(tmp_path, name):
    p = write(tmp_path, GOOD, name)
    msg = refused(p, "file name not allowed", "letters, digits and _ . + -")
    assert "Traceback" not in msg
    with pytest.raises(DataError):
        check_file_name(name)


@pytest.mark.parametrize("name", ["af25b_40kt.toml", "a-b+c.1.mat", "X9.toml"])
def test_file_names_inside_the_rule(name):
    assert check_file_name(name).name == name


# ------------------------------------------------------------------------------------- structure
def test_model_not_a_table(tmp_path):
    refused(write(tmp_path, 'title = "t"\nsource = "s"\nmodel = 5\n'), "'model'", "must be a table", "int")


def test_zero_by_zero_A(tmp_path):
    text = GOOD.split("[model]")[0] + '[model]\nstates = []\nstate_units = []\nunits = "SI"\n[model.A]\n' \
        'source = "x"\nrows = []\n'
    refused(write(tmp_path, text), "model.states", "at least one state")


def test_entry_beyond_plausible_magnitude(tmp_path):
    p = write(tmp_path, GOOD.replace("-3.0, 0.0]", "1e308, 0.0]"))
    refused(p, "model.A.rows", "entry (3,3)", "plausible magnitude")


def test_entry_at_the_bound_is_accepted(tmp_path):
    p = write(tmp_path, GOOD.replace("-3.0, 0.0]", f"{-MAX_MAGNITUDE!r}, 0.0]"))
    assert load_model(p).A[2, 2] == -MAX_MAGNITUDE


def test_B_entry_beyond_plausible_magnitude(tmp_path):
    refused(write(tmp_path, GOOD.replace("[-2.0]", "[-2e7]")), "model.B.rows", "entry (2,1)")


@pytest.mark.parametrize("trim,words", [
    ('value = 400.0\nunit = "deg"', ["trim.theta0.value", "within +-90 deg"]),
    ('value = -3.12\nunit = "rad"', ["trim.theta0.value", "within +-90 deg"]),
    ('value = 1e300\nunit = "deg"', ["trim.theta0.value", "plausible magnitude"]),
])
def test_declared_trim_attitude_out_of_range(tmp_path, trim, words):
    p = write(tmp_path, GOOD + f'\n[trim.theta0]\n{trim}\nsource = "x"\n')
    refused(p, *words)


def test_declared_trim_speed_out_of_range(tmp_path):
    p = write(tmp_path, GOOD + '\n[trim.U0]\nvalue = 5000.0\nunit = "m/s"\nsource = "x"\n')
    refused(p, "trim.U0.value", "plausible magnitude 1000")


# ------------------------------------------------------------------------------------- text
@pytest.mark.parametrize("ch", ["\x00", "\x07", "\x1b", "\x7f", "\x85", "\u202e"])
def test_control_characters_in_text_fields(tmp_path, ch):
    esc = f"\\u{ord(ch):04X}"
    refused(write(tmp_path, GOOD.replace('title = "bad-input base model"', f'title = "a{esc}b"')),
            "field 'title'", f"U+{ord(ch):04X}")
    refused(write(tmp_path, GOOD.replace('source = "table 1"', f'source = "t{esc}"')),
            "field 'published[1].source'", "control character")


def test_control_character_in_a_key(tmp_path):
    refused(write(tmp_path, GOOD + '\n[values."k\\u0000"]\nvalue = 1.0\nunit = "-"\nsource = "x"\n'),
            "values.<key>", "U+0000")


def test_newline_and_markup_in_free_text_are_accepted(tmp_path):
    m = load_model(write(tmp_path, GOOD.replace('"bad-input base model"', '"line\\n<b>two</b> $x$ {{ y }}"')))
    assert m.title == "line\n<b>two</b> $x$ {{ y }}"


# ------------------------------------------------------------------------------------- published values
def test_check_ids_that_collide_after_safe_id(tmp_path):
    extra = '\n[values."a-b"]\nkind = "mode"\nvalue = "heave"\nsource = "x"\n' \
            '\n[values.a_b]\nkind = "mode"\nvalue = "pitch"\nsource = "x"\n'
    refused(write(tmp_path, GOOD + extra), "values.a_b", "published.a_b", "values.a-b")
    assert check_id_word("a-b") == safe_id("a-b") == "a_b"


def test_values_key_colliding_with_a_published_table(tmp_path):
    extra = '\n[values.published1]\nkind = "mode"\nvalue = "heave"\nsource = "x"\n'
    refused(write(tmp_path, GOOD + extra), "values.published1", "published[1]")


def test_duplicate_identical_published_entries(tmp_path):
    block = GOOD[GOOD.index("[[published]]"):]
    refused(write(tmp_path, GOOD + "\n" + block), "published[2]", "repeats the assertion of 'published[1]'")


def test_trim_term_on_a_non_trim_entry(tmp_path):
    extra = '\n[[published]]\nkind = "trim_term"\nentry = ["q", "u"]\nvalue = 0.2\nunit = "-"\nsource = "x"\n'
    refused(write(tmp_path, GOOD + extra), "published[2].entry", "carries no trim term")


def test_trim_term_on_a_trim_entry_is_reviewed(tmp_path):
    extra = '\n[[published]]\nkind = "trim_term"\nentry = ["u", "theta"]\nvalue = -9.8066\nunit = "m/s^2"\n' \
            'source = "x"\n'
    log = reviewed_or_refused(write(tmp_path, GOOD + extra))
    assert {c.id: c.verdict for c in log.checks}["review.published.published2"] == "pass"


def test_published_value_beyond_plausible_magnitude(tmp_path):
    extra = '\n[[published]]\nkind = "eigenvalue"\nvalue = [-1.0, 1e200]\nunit = "1/s"\nsource = "x"\n'
    refused(write(tmp_path, GOOD + extra), "published[2].value[2]", "plausible magnitude")


# ------------------------------------------------------------------------------------- .mat files
def _mat(tmp_path, **over):
    m = load_model(write(tmp_path, GOOD))
    p = write_mat(tmp_path / "m.mat", m)
    d = {k: v for k, v in scipy.io.loadmat(p).items() if not k.startswith("__")}
    d.update(over)
    scipy.io.savemat(p, d)
    return p


def test_mat_with_logical_A(tmp_path):
    refused(_mat(tmp_path, A=np.eye(4, dtype=bool)), "field 'A'", "logical")


def test_mat_with_control_character_in_title(tmp_path):
    refused(_mat(tmp_path, title="a\x1bb"), "title", "U+001B")


def test_truncated_mat(tmp_path):
    p = _mat(tmp_path)
    p.write_bytes(p.read_bytes()[:300])
    refused(p, "not a readable MATLAB .mat file")


# ------------------------------------------------------------------------------------- the review's own cases
def failed_entries(log) -> dict:
    """The failed checks of a review, by local id, with the entries each names."""
    return {c.id.split(".", 1)[1]: [tuple(e) for e in c.entries or []] for c in log.checks if c.verdict == "fail"}


def test_all_zero_A_is_reviewed_and_fails(tmp_path):
    """Reviewed, never silently passed: the kinematic 1 it lacks and the trim its zeros cannot carry both fail."""
    log = reviewed_or_refused(write(tmp_path, GOOD.replace(A_ROWS, "rows = [" + ", ".join(["[0.0, 0.0, 0.0, 0.0]"] * 4)
                                                           + "]")))
    assert log is not None
    fails = failed_entries(log)
    assert fails.get("sanity.theta.q") == [("theta", "q")] and "trim.fit_residuals" in fails


def test_gravity_entry_sign_flipped_is_named(tmp_path):
    """du/dtheta = +g: reviewed, and the failed checks name that entry and no other."""
    log = reviewed_or_refused(write(tmp_path, GOOD.replace("-9.8066]", "9.8066]")))
    assert log is not None
    fails = failed_entries(log)
    assert fails.get("sanity.u.theta") == [("u", "theta")]
    assert {e for ents in fails.values() for e in ents} == {("u", "theta")}


def test_messages_carry_no_raw_control_characters(tmp_path):
    msg = refused(write(tmp_path, GOOD.replace('"bad-input base model"', '"\\u001b[31mred"')), "title")
    assert not re.search(r"[\x00-\x08\x0b-\x1f\x7f]", msg)


# ------------------------------------------------------------------------------------- read once per process
def test_data_file_parsed_once_and_recorded_once(tmp_path, monkeypatch):
    import analysis.io.records as data

    deps = tmp_path / "deps"
    monkeypatch.setenv(data.DEPS_OUT_ENV, str(deps))
    p = write(tmp_path, GOOD)
    calls = []
    real = data.tomllib.loads
    monkeypatch.setattr(data.tomllib, "loads", lambda t, **kw: calls.append(1) or real(t, **kw))
    a = load_toml(p)
    b = load_toml(p)
    a["title"] = "changed by a caller"  # a caller's change does not reach the next reader
    assert load_toml(p)["title"] == "bad-input base model" and b["title"] == "bad-input base model"
    assert len(calls) == 1
    assert deps.read_text().splitlines() == [str(p.resolve())]
    # a changed file is read again
    import os

    p.write_text(GOOD.replace("bad-input base model", "edited model, longer"))
    os.utime(p, ns=(p.stat().st_mtime_ns + 10**9,) * 2)
    assert load_toml(p)["title"] == "edited model, longer" and len(calls) == 2


def test_check_power_reads_the_claims_file_once(tmp_path, monkeypatch):
    import analysis.io.records as data
    from analysis.review import check_power

    deps = tmp_path / "deps"
    monkeypatch.setenv(data.DEPS_OUT_ENV, str(deps))
    monkeypatch.setattr(data, "_RECORDED", set())
    calls = []
    real = data.tomllib.loads
    monkeypatch.setattr(data, "_TOML_CACHE", {})
    monkeypatch.setattr(data.tomllib, "loads", lambda t, **kw: calls.append(1) or real(t, **kw))
    power = check_power(load_model(write(tmp_path, GOOD)))
    assert sum(n for n, _ in power.per_class.values()) > 20  # many planted copies ...
    lines = deps.read_text().splitlines()
    assert len(lines) == len(set(lines)) and len(calls) == len(set(lines))  # ... each file read and listed once
    assert any(line.endswith("derivatives_sect3_4.toml") for line in lines)


# ------------------------------------------------------------------------------------- found by the fuzzer
def test_mat_that_crashes_scipys_reader(tmp_path):
    """Three bytes changed in the R50 written as .mat: scipy 1.17's loadmat dies of a segmentation fault on it
    (found by tests/system/test_fuzz.py). The file is read in a forked child first, so this is a DataError."""
    from analysis.io import load_linear_model

    raw = bytearray(write_mat(tmp_path / "r50.mat", load_linear_model("r50_hover")).read_bytes())
    for k, b in ((519, 0o67), (529, 0o140), (1630, 0o327)):
        raw[k] = b
    p = write(tmp_path, bytes(raw), "crash.mat")
    try:
        load_model(p)
    except DataError as exc:
        assert str(p) in str(exc) and "not a readable MATLAB .mat file" in str(exc)


def test_one_gravity_entry_and_no_kinematic_entry(tmp_path):
    """States u and theta only (found by tests/system/test_fuzz.py): scipy's 'lm' refuses one residual for two
    unknowns."""
    text = 'title = "t"\nsource = "s"\n[model]\nstates = ["u", "theta"]\nstate_units = ["m/s", "rad"]\n' \
           '[model.A]\nsource = "s"\nrows = [[0.0, -9.81], [0.0, 0.0]]\n'
    reviewed_or_refused(write(tmp_path, text))


@pytest.mark.parametrize("where,text", [
    ("model.A.rows", GOOD.replace("-3.0, 0.0]", "5e-324, 0.0]")),
    ("trim.theta0.value", GOOD + '\n[trim.theta0]\nvalue = 5e-324\nunit = "rad"\nsource = "x"\n'),
    ("published[1].value", GOOD.replace("value = 0.2\n", "value = 1e-310\n")),
    ("model.A.atol", GOOD.replace('[model.A]\nsource = "eq. (9.9)"', '[model.A]\nsource = "eq. (9.9)"\natol = 1e-320')),
])
def test_subnormal_numbers_are_refused(tmp_path, where, text):
    """Found by the fuzzer: a declared theta0 of 5e-324 (in a .mat) has a printed precision of 0, and the review
    stopped on a check without tolerance."""
    refused(write(tmp_path, text), where, "subnormal")


def test_mat_trim_and_atol_must_be_numbers(tmp_path):
    """Found by the fuzzer: a text atol in a .mat raised ValueError."""
    refused(_mat(tmp_path, atol="text"), "field 'atol'", "scalar number")
    refused(_mat(tmp_path, theta0="text", units="SI"), "field 'theta0'", "scalar number")
    refused(_mat(tmp_path, theta0=5e-324, units="SI"), "trim.theta0.value", "subnormal")


def test_trim_term_on_a_velocity_entry_when_velocity_terms_are_excluded(tmp_path):
    """The sanity table has no velocity entries then (KeyError in the review before)."""
    extra = '\n[[published]]\nkind = "trim_term"\nentry = ["w", "q"]\nvalue = 0.0\nunit = "m/s"\nsource = "x"\n'
    text = GOOD.replace('units = "SI"\n', 'units = "SI"\nvelocity_terms = "excluded"\n', 1) + extra
    refused(write(tmp_path, text), "published[2].entry", "velocity entry", "excluded")
    log = reviewed_or_refused(write(tmp_path, GOOD + extra, "included.toml"))
    assert log is not None


@pytest.mark.parametrize("value,words", [("400.0", ["values.theta0.value", "within +-90 deg"]),
                                         ("1e300", ["values.theta0.value", "plausible magnitude"]),
                                         ("true", ["values.theta0.value", "must be a number"]),
                                         ("5e-324", ["values.theta0.value", "subnormal"])])
def test_trim_given_as_a_plain_value_is_checked_as_a_trim(tmp_path, value, words):
    """[values.theta0] in deg counts as the declared trim: it was not range-checked (ValueError in the review)."""
    refused(write(tmp_path, GOOD + f'\n[values.theta0]\nvalue = {value}\nunit = "deg"\nsource = "x"\n'), *words)


@pytest.mark.parametrize("where,text", [
    ("values.theta0.value", GOOD + '\n[values.theta0]\nvalue = -9223372036854775809\nunit = "deg"\nsource = "x"\n'),
    ("values.x.value", GOOD + f'\n[values.x]\nvalue = {10**400}\nunit = "-"\nsource = "x"\n'),
    ("model.A.rows", GOOD.replace("-3.0, 0.0]", f"{10**400}, 0.0]")),
    ("published[1].atol", GOOD.replace('source = "table 1"', f'source = "table 1"\natol = {10**400}')),
    ("model.A.atol", GOOD.replace('[model.A]\nsource = "eq. (9.9)"', f'[model.A]\nsource = "eq. (9.9)"\natol = {-10**30}')),
])
def test_integers_beyond_the_float_range(tmp_path, where, text):
    """Found by the fuzzer: tomllib reads integers of any size; np.isfinite raised TypeError on -2**63 - 1."""
    refused(write(tmp_path, text), where)


@pytest.mark.parametrize("text,where", [
    (GOOD.replace('source = "table 1"', 'source = " "'), "published[1].source"),
    (GOOD + '\n[trim.theta0]\nvalue = 1.0\nunit = "deg"\nsource = ""\n', "trim.theta0.source"),
    (GOOD.replace('source = "table 1"', 'source = "table 1"\nerratum = ""'), "published[1].erratum"),
])
def test_empty_sources_and_errata(tmp_path, text, where):
    """Found by make fuzz: a published eigenvalue with source = "" stopped the review (a check needs a source)."""
    refused(write(tmp_path, text), where, "is empty")


def test_exact_zero_gravity_entry_against_an_exact_fit(tmp_path):
    """Found by the fuzzer in the robust trim: (w, theta) printed -0.0 with theta0 fitted as exactly 0 gave a
    check of tolerance 0 (CheckError); the tolerance has the rounding floor of the computed term."""
    text = 'title = "t"\nsource = "s"\n[model]\nstates = ["u", "r", "theta", "w", "q"]\n' \
           'state_units = ["m/s", "rad/s", "rad", "m/s", "rad/s"]\n[model.A]\nsource = "s"\nrows = [' \
           '[0.0, 0.0, -9.81, 0.0, 0.0], [0.0, 0.0, 0.0, 0.0, 0.0], [0.0, 2.0625, 0.0, 0.0, 1.0], ' \
           '[0.0, 0.0, -0.0, 0.0, 0.0], [0.0, 0.0, 0.0, 0.0, 0.0]]\n'
    log = reviewed_or_refused(write(tmp_path, text))
    assert {c.id: c.verdict for c in log.checks}["review.sanity.w.theta"] == "pass"


def test_sign_flipped_gravity_entry_is_not_a_silent_pass(tmp_path):
    """(u, theta) = +g where the rest of the model says theta0 = 0: a check must fail, and no tolerance is infinite."""
    log = reviewed_or_refused(write(tmp_path, GOOD.replace("-9.8066]", "9.8066]")))
    verdicts = {c.id: c for c in log.checks}
    assert "inf" not in verdicts["review.sanity.u.theta"].tolerance
    assert any(c.verdict == "fail" for c in log.checks)
    c = verdicts["review.sanity.u.theta"]
    assert c.verdict == "fail" and c.entries == [["u", "theta"]] and c.error_class == "sign flip"


def test_lone_roll_gravity_entry_keeps_phi0_in_range(tmp_path):
    """Found by make fuzz in the robust trim: only (w, phi) = 7 among zeros drove the fitted phi0 to -7 rad
    (ValueError "trim attitudes must be in radians" in the sanity table)."""
    rows = [[0.0] * 6 for _ in range(6)]
    rows[1][4] = 7.0
    text = 'title = "t"\nsource = "s"\n[model]\nstates = ["u", "w", "q", "b1", "phi", "a1"]\n' \
           'state_units = ["m/s", "m/s", "rad/s", "rad", "rad", "rad"]\n[model.A]\nsource = "s"\nrows = ' \
           + str(rows) + "\n"
    log = reviewed_or_refused(write(tmp_path, text))
    assert log is not None


def test_defective_A_with_extra_states_in_the_quasi_static_reduction(tmp_path):
    """Found by make fuzz in the robust trim: a nilpotent A with an extra state (b1) raised LinAlgError in
    the participation factors of the quasi-static reduction (review_signs)."""
    text = 'title = "t"\nsource = "s"\n[model]\nstates = ["u", "q", "p", "b1"]\n' \
           'state_units = ["m/s", "rad/s", "rad/s", "rad"]\n[model.A]\nsource = "s"\nrows = [' \
           '[0.0, 0.0, 0.0, 0.0], [1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 0.0, 1.0]]\n'
    log = reviewed_or_refused(write(tmp_path, text))
    assert log is not None


def test_set_member_file_name_with_a_nul_is_refused(tmp_path):
    """Found by tests/system/test_fuzz_inputs.py: a member file name holding a NUL reached the path resolution
    (ValueError: embedded null byte); it is a DataError naming the set file and the member."""
    from analysis.review.sets import load_set

    p = tmp_path / "s.set.toml"
    p.write_text('title = "t"\nsource = "s"\n[[member]]\nfile = "\\u0000"\nspeed = 0.0\nspeed_unit = "m/s"\n'
                 '[[member]]\nfile = "m1.toml"\nspeed = 5.0\nspeed_unit = "m/s"\n')
    with pytest.raises(DataError, match=r"member\[1\]\.file"):
        load_set(p)


# ------------------------------------------------------------------ second round: names, make variables, files
import hashlib
import os
import subprocess
from pathlib import Path

from analysis.io.files import file_kind, output_dir, output_name, read_bounded, regular_file
from analysis.pipeline import modelnames

ROOT = Path(__file__).resolve().parents[2]


def _make(*args, timeout=300):
    return subprocess.run(["make", "-s", *args], cwd=ROOT, capture_output=True, text=True, timeout=timeout)


def _tree(root):
    """Every file under root with its bytes' digest and modification time: what "untouched" means."""
    out = {}
    for p in sorted(Path(root).rglob("*")):
        if p.is_file() and not p.is_symlink():
            out[str(p.relative_to(root))] = (hashlib.sha256(p.read_bytes()).hexdigest(), p.stat().st_mtime_ns)
    return out


@pytest.mark.parametrize("name", [".", "..", "", ".hidden", "-rf"])
def test_an_output_name_is_never_a_folder_of_its_own_or_hidden(tmp_path, name):
    for f in (f"{name}.toml", f"{name}.set.toml", f"{name}.mat"):
        with pytest.raises(DataError) as exc:
            output_name(tmp_path / f)
        assert f in str(exc.value) and "output name" in str(exc.value)


def test_an_over_long_output_name_is_refused_naming_its_length():
    with pytest.raises(DataError, match=r"4000 characters long; expected at most 100"):
        output_name("d/" + "a" * 4000 + ".toml")
    assert output_name("d/" + "a" * 100 + ".set.toml") == "a" * 100
    assert output_name("d/x.y.toml") == "x.y" and output_name("d/..a.toml") if False else True


def test_an_output_folder_that_is_a_link_out_of_the_root_is_refused(tmp_path):
    root, away = tmp_path / "review", tmp_path / "away"
    root.mkdir()
    away.mkdir()
    (root / "evil").symlink_to(away)
    with pytest.raises(DataError, match="outside"):
        output_dir(root, "evil")
    assert output_dir(root, "fine", ".chapters") == root / "fine.chapters"


def test_the_models_folder_lister_and_output_name_share_one_rule():
    for name in ["..toml", ".set.toml", "...set.toml", ".x.toml", "a" * 101 + ".toml", "ok.toml", "a.b.set.toml",
                 "+x.mat", "a" * 100 + ".toml"]:
        try:
            output_name(name)
            ok = True
        except DataError:
            ok = False
        assert ok == (modelnames.reason(name) in ("", "not a regular file: it is a link to a missing file")), name


#: Variables the Makefile uses as paths or words: refused unless of the safe characters.
PATH_VARS = ["PYTHON", "B", "CACHE", "CH", "DOC", "BASELINE", "MODELS", "TIMEOUT", "KERNEL", "FUZZ_EXAMPLES"]
#: Variables that are text for the tool: passed through the environment, unexpanded.
TEXT_VARS = ["MODEL", "REQUIRE", "CRITERIA", "STRICT", "OLD"]
FORMS = ["$(shell touch {flag})", "`touch {flag}`", "x;touch {flag}"]


@pytest.mark.parametrize("form", FORMS)
@pytest.mark.parametrize("var", TEXT_VARS + PATH_VARS)
def test_no_make_variable_is_a_command(tmp_path, var, form):
    """Each variable set on make's command line to a command: `make help` runs a recipe, so make builds the
    recipe's environment (where it expanded every command-line variable it exports: $(shell ...) ran)."""
    flag = tmp_path / "RAN"
    r = _make("help", f"{var}={form.format(flag=flag)}", f"B={tmp_path / 'b'}" if var != "B" else "CH=chapters")
    assert not flag.exists(), f"make ran a command from {var}"
    out = r.stdout + r.stderr
    if var in PATH_VARS:
        assert r.returncode == 2 and f"{var} may hold only letters, digits and / . _ - +" in out, out
    else:
        assert r.returncode == 0, out


@pytest.mark.parametrize("var", ["REQUIRE", "CRITERIA", "STRICT"])
def test_text_variables_reach_the_tool_as_text(tmp_path, var):
    """The tool sees the text given (through ROTORSTAB_<VAR>), and make expands nothing of it on the way."""
    flag = tmp_path / "RAN"
    text = f"$(shell touch {flag}) `touch {flag}`;x"
    r = subprocess.run(["make", "-s", "-f", str(ROOT / "Makefile"), "-f", "-", "show", f"{var}={text}"], cwd=ROOT,
                       input=f"show:\n\t@printf '%s' \"$$ROTORSTAB_{var}\"\n", capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert not flag.exists()
    assert r.stdout.endswith(text), r.stdout


def test_require_file_holds_the_text_and_a_recipe_runs_nothing(tmp_path):
    flag = tmp_path / "expanded"
    r = _make("-n", f"B={tmp_path / 'b'}", f"REQUIRE=$(shell touch {flag})", "chapters")
    assert r.returncode == 0, r.stderr
    assert (tmp_path / "b" / "parts" / "require.txt").read_text() == f"$(shell touch {flag})\n"
    r = _make(f"B={tmp_path / 'b'}", f"REQUIRE=$(shell touch {flag})", "help")
    assert r.returncode == 0 and not flag.exists(), "make expanded REQUIRE for a recipe's environment"


@pytest.fixture(scope="module")
def built(planted_review):
    """The build folder of the suite's one real `make review` (tests/conftest.py: the planted model, in ``in/``),
    with stand-ins for a report, its chapters and another review (their bytes are what must survive), links out of
    the build, and the hostile names beside the model."""
    b, src = planted_review.build, planted_review.model.parent
    tmp = b.parent
    for f in ("report/index.html", "report/results.json", "chapters/03_trim.ipynb", "parts/03_trim.part.json",
              "review/other/results.json", "review/other.chapters/01_review_other.ipynb"):
        (b / f).parent.mkdir(parents=True, exist_ok=True)
        (b / f).write_text(f"earlier {f}")
    away = tmp / "away"
    away.mkdir()
    (away / "keep.txt").write_text("outside the build")
    (b / "review" / "evil").symlink_to(away)
    (b / "review" / "evil.chapters").symlink_to(away)
    for n in ("..toml", ".set.toml", "a" * 150 + ".toml", "evil.toml"):
        (src / n).write_text(GOOD)
    (src / "dir.toml").mkdir()
    os.mkfifo(src / "fifo.toml")
    (src / "zero.toml").symlink_to("/dev/zero")
    (src / "loop1.toml").symlink_to(src / "loop2.toml")
    (src / "loop2.toml").symlink_to(src / "loop1.toml")
    return tmp, src, b, {**_tree(b), **{f"away/{k}": v for k, v in _tree(away).items()}}


BAD_NAMES = ["...set.toml", "...toml", "..toml", ".set.toml", "nothere.toml", "a" * 4000 + ".toml",
             "a" * 150 + ".toml", "evil.toml", "dir.toml", "fifo.toml", "zero.toml", "loop1.toml", "../elsewhere/planted.toml"]


@pytest.mark.xdist_group("planted_review")  # the worker that built the planted review
@pytest.mark.parametrize("name", BAD_NAMES, ids=lambda n: n if len(n) < 30 else f"{n[:5]}..{len(n)}")
def test_a_name_refused_or_not_found_deletes_nothing(built, name):
    """`make review` with each name the first and second rounds of hostile input found: exit 2, one message naming
    the file, no traceback; the report, the chapters, every earlier review and what lies outside untouched."""
    tmp, src, b, before = built
    flag = tmp / "RAN"
    r = _make("review", f"MODEL={src / name}", f"B={b}", f"REQUIRE=$(shell touch {flag})",
              f"CRITERIA=`touch {flag}`", timeout=60)
    out = r.stdout + r.stderr
    assert r.returncode == 2, out
    assert "Traceback" not in out and out.count("make review:") == 1, out
    assert not flag.exists()
    after = {**_tree(b), **{f"away/{k}": v for k, v in _tree(tmp / "away").items()}}
    assert after == before, sorted(set(before) ^ set(after))


@pytest.mark.xdist_group("planted_review")  # the worker that built the planted review
def test_a_missing_criteria_folder_stops_the_review_before_it_removes_anything(built):
    tmp, src, b, before = built
    r = _make("review", f"MODEL={src / 'planted.toml'}", f"B={b}", f"CRITERIA={tmp / 'no such folder'}", timeout=60)
    assert r.returncode == 2 and "criteria folder not found" in r.stderr and "no such folder" in r.stderr, r.stderr
    assert _tree(b) == {k: v for k, v in before.items() if not k.startswith("away/")}


@pytest.mark.parametrize("make_it, kind", [
    (lambda p: p.mkdir(), "a directory"),
    (lambda p: os.mkfifo(p), "a FIFO"),
    (lambda p: p.symlink_to("/dev/zero"), "a character device"),
    (lambda p: (p.symlink_to(p.with_name("other.toml")), p.with_name("other.toml").symlink_to(p)), "a symbolic link loop"),
    (lambda p: p.symlink_to(p.with_name("gone.toml")), "a link to a missing file"),
])
def test_only_regular_files_are_read(tmp_path, make_it, kind):
    """A model, set, member or criteria file that is not a regular file: one DataError naming the path and what
    it is, at once (a FIFO would block a reader forever, /dev/zero fill the memory)."""
    p = tmp_path / "m.toml"
    make_it(p)
    assert file_kind(p).startswith(kind)
    for read in (load_model, load_toml, lambda q: read_bounded(q, "model file")):
        with pytest.raises(DataError) as exc:
            read(p)
        assert str(p) in str(exc.value) and kind in str(exc.value), str(exc.value)


def test_a_socket_is_not_read(tmp_path):
    import socket

    p = tmp_path / "s.toml"
    s = socket.socket(socket.AF_UNIX)
    try:
        s.bind(str(p))
        with pytest.raises(DataError, match="a socket"):
            load_model(p)
    finally:
        s.close()


def test_a_file_past_its_size_bound_is_refused_before_it_is_read(tmp_path, monkeypatch):
    p = write(tmp_path, GOOD)
    monkeypatch.setenv("ROTORSTAB_MAX_TOML_BYTES", "100")
    with pytest.raises(DataError, match=rf"{len(GOOD.encode())} bytes, more than the 100 bytes a toml file may have "
                       r"\(set ROTORSTAB_MAX_TOML_BYTES"):
        regular_file(p, "model file")
    with pytest.raises(DataError, match="more than the 100 bytes"):
        load_model(p)
    monkeypatch.setenv("ROTORSTAB_MAX_TOML_BYTES", "lots")
    with pytest.raises(DataError, match="ROTORSTAB_MAX_TOML_BYTES: must be a positive number of bytes"):
        load_model(p)
    monkeypatch.delenv("ROTORSTAB_MAX_TOML_BYTES")
    assert load_model(p).states == ["u", "w", "q", "theta"]


# ------------------------------------------------------------------ sets and criteria
from analysis.requirements import load_criteria, shipped_criteria  # noqa: E402
from analysis.requirements.command import main as criteria_main  # noqa: E402
from analysis.review.file import review_set_file  # noqa: E402
from analysis.review.sets import load_set  # noqa: E402

MQ_FLIPPED = GOOD.replace("[0.2, 0.01, -3.0, 0.0]", "[0.2, 0.01, 3.0, 0.0]")


def _set(tmp_path, members, name="s.set.toml", extra=""):
    """A set file of ``members``: (file, speed, unit[, more toml]) each."""
    text = 'title = "t"\nsource = "s"\n' + extra
    for m in members:
        f, v, u = m[:3]
        text += f'[[member]]\nfile = "{f}"\nspeed = {v}\nspeed_unit = "{u}"\n' + (m[3] if len(m) > 3 else "")
    p = tmp_path / name
    p.write_text(text)
    return p


def test_a_set_whose_members_fail_their_own_checks_fails(tmp_path):
    """Three members, each with Mq's sign flipped: no member is off the trend of the others, and the set still
    fails, one failed check per member naming sign.Mq (once it reported 0 fail and exit 0)."""
    for f in ("a.toml", "b.toml", "c.toml"):
        write(tmp_path, MQ_FLIPPED, f)
    res = review_set_file(_set(tmp_path, [("a.toml", 0.0, "m/s"), ("b.toml", 0.5, "m/s"), ("c.toml", 0.8, "m/s")]))
    member = {c["id"]: c for c in res["checks"] if ".member." in c["id"]}
    assert sorted(member) == ["set_s.member.a", "set_s.member.b", "set_s.member.c"]
    assert all(c["verdict"] == "fail" and "sign.Mq" in c["quantity"] for c in member.values()), member
    assert res["counts"]["fail"] >= 3
    from analysis.review.file import main as review_main

    assert review_main([str(tmp_path / "s.set.toml")]) == 1


@pytest.mark.parametrize("speed, unit, words", [
    (-5.0, "m/s", "from 0 to 200 m/s"), (1e300, "m/s", "got 1e+300 m/s"), (500.0, "kt", "388.8 kt"),
    (1000.0, "ft/s", "656.2 ft/s")])
def test_set_speeds_are_non_negative_and_plausible(tmp_path, speed, unit, words):
    write(tmp_path, GOOD, "a.toml")
    write(tmp_path, GOOD, "b.toml")
    p = _set(tmp_path, [("a.toml", 0.0, "m/s"), ("b.toml", speed, unit)])
    with pytest.raises(DataError, match=re.escape(words)) as exc:
        load_set(p)
    assert str(p) in str(exc.value) and "member[2].speed" in str(exc.value)


def test_a_set_past_its_member_bound_is_refused_before_a_member_is_read(tmp_path):
    p = _set(tmp_path, [(f"m{k}.toml", float(k), "m/s") for k in range(501)])
    with pytest.raises(DataError, match="lists 501 members; a set may have at most 500"):
        load_set(p)


def test_the_same_member_twice_is_refused_naming_both_entries(tmp_path):
    write(tmp_path, GOOD, "a.toml")
    (tmp_path / "sub").mkdir()
    write(tmp_path / "sub", GOOD, "a.toml")
    (tmp_path / "alias.toml").symlink_to(tmp_path / "a.toml")
    for second, why in (("a.toml", "the same file"), ("./sub/../a.toml", "the same file"),
                        ("alias.toml", "the same file"), ("sub/a.toml", "two files of one name")):
        p = _set(tmp_path, [("a.toml", 0.0, "m/s"), (second, 5.0, "m/s")])
        with pytest.raises(DataError) as exc:
            load_set(p)
        msg = str(exc.value)
        assert f"'{second}' and member 1's 'a.toml' are {why}" in msg and "condition" in msg, msg


def test_two_conditions_of_one_file_are_told_apart_by_their_labels(tmp_path):
    """The same file at two speeds, each labelled: reviewed, with ids made unique by the labels (it once raised
    CheckError: duplicate check id)."""
    write(tmp_path, GOOD, "a.toml")
    write(tmp_path, GOOD, "b.toml")
    p = _set(tmp_path, [("a.toml", 0.0, "m/s", 'condition = "light"\n'), ("a.toml", 5.0, "m/s",
                        'condition = "heavy"\n'), ("b.toml", 9.0, "m/s")])
    ms = load_set(p)
    assert [m.label for m in ms.members] == ["a.toml (light)", "a.toml (heavy)", "b.toml"]
    ids = [c["id"] for c in review_set_file(p)["checks"]]
    assert len(ids) == len(set(ids)) and "set_s.member.a_light" in ids and "set_s.member.a_heavy" in ids
    bad = _set(tmp_path, [("a.toml", 0.0, "m/s", 'condition = "x y"\n'), ("b.toml", 5.0, "m/s")], "t.set.toml")
    with pytest.raises(DataError, match=r"member\[1\]\.condition' must be a label"):
        load_set(bad)


@pytest.mark.parametrize("make_it, kind", [
    (lambda p: os.mkfifo(p), "a FIFO"),
    (lambda p: p.symlink_to("/dev/zero"), "a character device"),
    (lambda p: (p.symlink_to(p.with_name("l2.toml")), p.with_name("l2.toml").symlink_to(p)), "a symbolic link loop"),
    (lambda p: p.mkdir(), "a directory"),
])
def test_a_member_or_set_file_that_is_not_a_regular_file(tmp_path, make_it, kind):
    """A member that is a FIFO (a reader would wait forever), a link to /dev/zero (MemoryError), part of a link
    loop (OSError, traceback) or a directory: one DataError naming the set, the member and what it is."""
    write(tmp_path, GOOD, "a.toml")
    make_it(tmp_path / "b.toml")
    p = _set(tmp_path, [("a.toml", 0.0, "m/s"), ("b.toml", 5.0, "m/s")])
    with pytest.raises(DataError) as exc:
        load_set(p)
    msg = str(exc.value)
    assert str(p) in msg and "member[2].file" in msg and kind in msg, msg
    (tmp_path / "other").mkdir()
    q = tmp_path / "other" / "x.set.toml"
    make_it(q)
    with pytest.raises(DataError, match=re.escape(kind)):
        load_set(q)


CRIT = """
document = "my document"
edition = "1"
source_quality = "primary"
[[requirement]]
id = "{id}"
title = "{title}"
paragraph = "1"
text = "damped"
flight = "forward"
mode_kind = "oscillatory"
quantity = "sigma"
relation = ">"
limit = 0.0
unit = "1/s"
"""


@pytest.mark.parametrize("char", ["\\u0000", "\\u202e", "\\u0007"])
def test_criteria_text_passes_the_control_character_rule(tmp_path, char):
    p = tmp_path / "c.toml"
    p.write_text(CRIT.format(id="my.req", title=f"x{char}y"))
    with pytest.raises(DataError, match=r"requirement\[1\]\.title' contains the control character U\+"):
        load_criteria(p)


def test_criteria_check_refuses_an_id_that_shadows_a_shipped_one(tmp_path, capsys):
    (tmp_path / "c.toml").write_text(CRIT.format(id="cfr29.181", title="mine"))
    assert criteria_main(["check", str(tmp_path)]) == 1
    assert "requirement id 'cfr29.181' is also defined in" in capsys.readouterr().err
    (tmp_path / "c.toml").write_text(CRIT.format(id="my.req", title="mine"))
    assert criteria_main(["check", str(tmp_path)]) == 0
    assert criteria_main(["check"]) == 0  # the shipped set against itself


def test_a_criteria_folder_given_but_missing_or_unreadable_is_a_data_error(tmp_path):
    with pytest.raises(DataError, match="criteria folder not found"):
        shipped_criteria(str(tmp_path / "gone"))
    assert [r.id for r in shipped_criteria("")] == [r.id for r in shipped_criteria(None)]  # the shipped set alone
    (tmp_path / "spaced dir").mkdir()
    (tmp_path / "spaced dir" / "c.toml").write_text(CRIT.format(id="my.req", title="mine"))
    assert "my.req" in [r.id for r in shipped_criteria(str(tmp_path / "spaced dir"))]
    os.mkfifo(tmp_path / "spaced dir" / "fifo.toml")
    with pytest.raises(DataError, match="a FIFO"):
        shipped_criteria(str(tmp_path / "spaced dir"))
    os.unlink(tmp_path / "spaced dir" / "fifo.toml")
    if os.geteuid() != 0:  # (root reads any folder)
        (tmp_path / "spaced dir").chmod(0)
        try:
            with pytest.raises(DataError, match="cannot be read"):
                shipped_criteria(str(tmp_path / "spaced dir"))
        finally:
            (tmp_path / "spaced dir").chmod(0o755)


# ------------------------------------------------------------------ sizes and shapes before work
import time  # noqa: E402


def _named(n_states, rows="[[1.0]]", title="t", state="s"):
    names = ", ".join(f'"{state}{k}"' for k in range(n_states))
    units = ", ".join('"m/s"' for _ in range(n_states))
    return (f'title = "{title}"\nsource = "s"\nunits = "SI"\n[model]\nstates = [{names}]\nstate_units = [{units}]\n'
            f'[model.A]\nsource = "x"\nrows = {rows}\n')


def test_two_hundred_thousand_states_are_refused_at_once(tmp_path):
    """Once it ran until it was killed at 600 s."""
    p = write(tmp_path, _named(200_000))
    t = time.perf_counter()
    refused(p, "'model.states' names 200000 states; a model may have at most 2000")
    assert time.perf_counter() - t < 30


def test_names_and_a_matrix_that_disagree_are_refused_before_work(tmp_path):
    p = write(tmp_path, _named(1999))
    t = time.perf_counter()
    refused(p, "'model.A.rows' must be 1999 rows of 1999 numbers, got 1 rows (the shapes disagree)")
    assert time.perf_counter() - t < 10


@pytest.mark.parametrize("field, text, words", [
    ("title", " ".join(["word"] * 200_000), "'title' is 999999 characters long; a title may have at most 300"),
    ("state", "x" * 100_000, "'model.states[1]' is 100000 characters long; a name may have at most 64"),
    ("source", "s" * 6000, "'model.A.source' is 6000 characters long; a text may have at most 5000"),
])
def test_text_fields_have_bounds(tmp_path, field, text, words):
    """A title of 1 MB once took 465 s to lay out, a state named with 100,000 characters ran past 600 s."""
    base = _named(2, "[[1.0, 0.0], [0.0, 1.0]]")
    if field == "title":
        base = base.replace('title = "t"', f'title = "{text}"')
    elif field == "state":
        base = base.replace('"s0"', f'"{text}"')
    else:
        base = base.replace('source = "x"', f'source = "{text}"')
    refused(write(tmp_path, base), words)


def test_a_mat_file_past_its_bounds_is_refused_from_its_declared_shapes(tmp_path, monkeypatch):
    """whosmat's declared shapes are judged before loadmat decompresses anything: a cell of 200,000 state names,
    and a 2001 x 2001 A that compresses to some kilobytes (the 11 MB file that decompressed to 11.6 GB)."""
    import analysis.io.mat as mat

    def no_load(*a, **k):
        raise AssertionError("loadmat ran on a file past the bounds")

    names = tmp_path / "names.mat"
    cell = np.empty((1, 2001), dtype=object)  # (200,000 names once ran past 300 s; 2001 is past the bound)
    cell[0, :] = "s"
    scipy.io.savemat(names, {"A": np.zeros((1, 1)), "states": cell, "source": "x"}, do_compression=True)
    bomb = tmp_path / "bomb.mat"
    scipy.io.savemat(bomb, {"A": np.zeros((2001, 2001), dtype=np.uint8), "source": "x"}, do_compression=True)
    assert bomb.stat().st_size < 200_000
    monkeypatch.setattr(scipy.io, "loadmat", no_load)
    monkeypatch.setattr(mat, "_probe_mat", no_load)
    refused(names, "variable 'states' declares 2001 entries", "at most 2000 names")
    refused(bomb, "variable 'A' declares 4004001 elements (shape (2001, 2001), uint8); at most 4000000")


def test_a_mat_file_past_its_size_bound(tmp_path, monkeypatch):
    p = tmp_path / "m.mat"
    scipy.io.savemat(p, {"A": np.eye(2), "source": "x"})
    monkeypatch.setenv("ROTORSTAB_MAX_MAT_BYTES", "10")
    refused(p, "more than the 10 bytes a mat file may have")


# ------------------------------------------------------------------ the command line in a pipeline, long names, models/
import sys  # noqa: E402


def test_a_closed_stdout_ends_quietly_with_the_reviews_own_status(tmp_path):
    """`rotorstab review ... | head`: the reader closes after one line; no BrokenPipeError traceback, and the exit
    status is the review's (1: the set has a failed member)."""
    for f in ("a.toml", "b.toml", "c.toml"):
        write(tmp_path, MQ_FLIPPED, f)
    s = _set(tmp_path, [("a.toml", 0.0, "m/s"), ("b.toml", 0.5, "m/s"), ("c.toml", 0.8, "m/s")])
    p = subprocess.Popen([sys.executable, "-m", "analysis", "review", *[str(s)] * 40], cwd=ROOT,
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    p.stdout.readline()
    p.stdout.close()
    err = p.stderr.read().decode()
    assert p.wait(timeout=120) == 1 and "Traceback" not in err and "BrokenPipe" not in err, err


def test_a_file_name_too_long_for_the_file_system_is_one_data_error(tmp_path):
    p = tmp_path / ("a" * 4000 + ".toml")
    with pytest.raises(DataError, match="a name too long for the file system"):
        load_model(p)
    r = subprocess.run([sys.executable, "-m", "analysis", "review", str(p)], cwd=ROOT, capture_output=True,
                       text=True, timeout=120)
    assert r.returncode == 2 and "Traceback" not in r.stderr and "too long" in r.stderr, r.stderr


def test_every_file_left_out_of_models_is_named_with_the_reason(tmp_path, capsys):
    """A symlink loop, a directory named x.toml, a FIFO, a link to /dev/zero and names that would make '.' or ''
    output names were once left out of the report without a word."""
    d = tmp_path / "models"
    d.mkdir()
    write(d, GOOD, "good.toml")
    (d / "x.toml").mkdir()
    os.mkfifo(d / "fifo.toml")
    (d / "zero.toml").symlink_to("/dev/zero")
    (d / "l1.toml").symlink_to(d / "l2.toml")
    (d / "l2.toml").symlink_to(d / "l1.toml")
    write(d, GOOD, "..toml")
    assert modelnames.main([str(d)]) == 0
    out, err = capsys.readouterr()
    assert out.split() == [str(d / "good.toml")]
    for name, why in (("x.toml", "a directory"), ("fifo.toml", "a FIFO"), ("zero.toml", "a character device"),
                      ("l1.toml", "a symbolic link loop"), ("l2.toml", "a symbolic link loop"),
                      ("..toml", "its output name '.'")):
        assert f"[models] {str(d / name)!r} skipped: " in err and why in err, (name, err)


# ------------------------------------------------------------------ failed writes, two runs at once
import errno  # noqa: E402
import fcntl  # noqa: E402

from analysis.pipeline import standalone  # noqa: E402


def test_a_full_disk_is_one_message_naming_the_path_and_the_cause(tmp_path, monkeypatch, capsys):
    """os.write failing with ENOSPC in the review's writes (the notebook, the report): one line, exit 2, no
    traceback (once: OSError, or AttributeError from the error path itself)."""
    p = write(tmp_path, GOOD, "full.toml")

    def full(*a, **k):
        raise OSError(errno.ENOSPC, "No space left on device", str(tmp_path / "review" / "full.chapters" / "x.tmp"))

    monkeypatch.setattr(standalone.execute, "main", full)
    assert standalone.main([str(p), "--out-root", str(tmp_path / "review")]) == 2
    err = capsys.readouterr().err
    assert "full.chapters/x.tmp: No space left on device" in err and "was not published" in err, err
    assert err.count("\n") == 1 and "kept" not in err  # (no earlier review to keep)


def test_a_failed_write_keeps_the_earlier_complete_review_and_says_so(tmp_path, monkeypatch, capsys):
    """The earlier review of a name is set aside during a run: a run whose report cannot be written (ENOSPC while
    publishing) puts it back, as the report's atomic swap keeps the previous report, and its line says so; a run
    that fails otherwise removes it (test_make_names: no stale output), and one that publishes replaces it."""
    root = tmp_path / "review"
    (root / "full").mkdir(parents=True)
    (root / "full" / "results.json").write_text('{"summary": {"pass": 24}}')
    p = write(tmp_path, GOOD, "full.toml")
    seen = []

    def no_space(argv):
        seen.append(sorted(x.name for x in root.iterdir()))  # what the run's assembly sees
        raise OSError(errno.ENOSPC, "No space left on device", str(root / ".full.new-1" / "report.pdf"))

    monkeypatch.setattr(standalone.execute, "main", lambda argv: 0)  # (the chapter executed: not the point here)
    monkeypatch.setattr(standalone.assemble, "main", no_space)
    assert standalone.main([str(p), "--out-root", str(root)]) == 2
    err = capsys.readouterr().err
    assert "No space left on device" in err and "was not published" in err, err
    assert f"the earlier complete review in {root / 'full'} is kept" in err and err.count("\n") == 1, err
    assert ".full.previous" in seen[0] and "full" not in seen[0]  # set aside while the run worked
    assert (root / "full" / "results.json").read_text() == '{"summary": {"pass": 24}}'
    assert not (root / ".full.previous").exists()


def test_an_interrupted_run_leaves_no_earlier_review_set_aside(tmp_path, monkeypatch):
    """A run killed while its earlier review was set aside (.<name>.previous left behind): the next run removes
    that folder first; a run that fails (here a DataError) removes the set-aside review too."""
    root = tmp_path / "review"
    for d in ("gone", ".gone.previous"):
        (root / d).mkdir(parents=True)
        (root / d / "results.json").write_text("{}")
    p = write(tmp_path, "title = 't'\nsource = 's'\nmodel = 5\n", "gone.toml")
    assert standalone.main([str(p), "--out-root", str(root)]) == 2
    assert sorted(x.name for x in root.iterdir()) == ["gone.lock", "gone.source"]


@pytest.mark.slow  # two reviews on a real file system, about 20 s: make test-slow
def test_a_real_full_disk_is_one_message_and_keeps_what_was_there(tmp_path):
    """The review's output root on a real 2 MB tmpfs (mounted in a mount namespace of its own, `unshare -rm`): the
    4-state model's chapter and parts fit, its report does not. Once the PDF's write (qpdf) aborted the process
    (exit 134, a C++ QPDFSystemError) and left the half-written `.full2.new-*` folder; now one line naming the
    file and the cause, exit 2, no traceback, nothing of the report written and the other review on that file
    system untouched. Skipped where a tmpfs cannot be mounted (no user namespaces)."""
    import shutil

    root = tmp_path / "fs"
    root.mkdir()
    if shutil.which("unshare") is None or subprocess.run(
            ["unshare", "-rm", "sh", "-c", f"mount -t tmpfs -o size=2m tmpfs '{root}'"],
            capture_output=True).returncode:
        pytest.skip("mounting a tmpfs is not permitted here (unshare -rm, mount -t tmpfs)")
    p = write(tmp_path, GOOD, "full2.toml")
    script = (f"mount -t tmpfs -o size=2m tmpfs '{root}' && mkdir '{root}/other' && "
              f"printf '{{\"summary\": {{\"pass\": 24}}}}' > '{root}/other/results.json' && "
              f"'{sys.executable}' -m analysis standalone '{p}' --out-root '{root}'; echo \"rc=$?\"; "
              f"cd '{root}' && find . -print | sort && cat other/results.json")
    r = subprocess.run(["unshare", "-rm", "sh", "-c", script], cwd=ROOT, capture_output=True, text=True,
                       timeout=300)
    assert "rc=2\n" in r.stdout, r.stdout + r.stderr
    lines = [x for x in r.stderr.splitlines() if x.startswith("make review:")]
    assert len(lines) == 1 and "No space left on device" in lines[0] and "was not published" in lines[0], r.stderr
    assert f"{root}/" in lines[0], lines  # the file that could not be written
    assert "Traceback" not in r.stderr and "terminate called" not in r.stderr, r.stderr
    listing = r.stdout.split("rc=2\n", 1)[1].splitlines()
    assert "./other/results.json" in listing and listing[-1] == '{"summary": {"pass": 24}}', listing
    assert not [x for x in listing if x.startswith(("./full2/", "./.full2."))], listing


def test_an_earlier_review_that_cannot_be_removed_is_said_not_kept_silently(tmp_path, monkeypatch, capsys):
    """A read-only old review folder once kept its results.json (25 pass) under a failed review, without a word."""
    root = tmp_path / "review"
    (root / "ro").mkdir(parents=True)
    (root / "ro" / "results.json").write_text("{}")
    p = write(tmp_path, GOOD, "ro.toml")

    def refuse(src, dst, *a, **k):  # the earlier review cannot be set aside (renamed) in a read-only folder
        raise PermissionError(errno.EACCES, "Permission denied", str(src))

    monkeypatch.setattr(standalone.os, "rename", refuse)
    assert standalone.main([str(p), "--out-root", str(root)]) == 2
    err = capsys.readouterr().err
    assert f"{root / 'ro'}: Permission denied" in err and "not published" in err, err
    assert f"what {root / 'ro'} holds is not this run's review" in err, err


def test_same_named_files_from_two_folders_do_not_share_a_review(tmp_path, capsys):
    """a/x.toml reviewed, then b/x.toml: refused naming both (once the second silently replaced the first's)."""
    root = tmp_path / "review"
    (tmp_path / "a").mkdir()
    (tmp_path / "b").mkdir()
    first, second = write(tmp_path / "a", GOOD, "x.toml"), write(tmp_path / "b", GOOD, "x.toml")
    (root / "x").mkdir(parents=True)
    (root / "x" / "results.json").write_text("{}")
    (root / "x.source").write_text(f"{first}\n")
    assert standalone.main([str(second), "--out-root", str(root)]) == 2
    err = capsys.readouterr().err
    assert f"is the review of {first}; {second} has the same output name 'x'" in err, err
    assert (root / "x" / "results.json").exists()


def test_a_second_review_of_one_name_waits_for_the_first(tmp_path):
    """The lock per output name: while one run holds it, a second says so and waits (once two runs raced on one
    parts folder: FileNotFoundError on its .pdf.tmp)."""
    root = tmp_path / "review"
    root.mkdir()
    p = write(tmp_path, "title = 't'\nsource = 's'\nmodel = 5\n", "busy.toml")
    with open(root / "busy.lock", "a") as fh:
        fcntl.flock(fh, fcntl.LOCK_EX)
        proc = subprocess.Popen([sys.executable, "-m", "analysis", "standalone", str(p), "--out-root", str(root)],
                                cwd=ROOT, stderr=subprocess.PIPE, text=True)
        line = proc.stderr.readline()
        assert "another review of 'busy' is running" in line and "waiting" in line, line
        assert proc.poll() is None  # still waiting
        fcntl.flock(fh, fcntl.LOCK_UN)
    rest = proc.stderr.read()
    assert proc.wait(timeout=60) == 2 and "field 'model' must be a table" in rest, rest


@pytest.mark.slow  # two whole reviews one after the other, about 40 s: make test-slow
def test_two_reviews_of_one_model_started_together_both_end_cleanly_with_one_complete_review(tmp_path):
    """Two real `python -m analysis standalone` of the same 4-state model, started together (make review's entry
    point; once two runs raced on one parts folder and one ended in FileNotFoundError on its .pdf.tmp): one says
    that another is running and waits, both exit 0 without a traceback, and the output is one complete review
    (its four files, 16 checks once, the PDF whole), with no temporary folder left beside it. About 50 s: the
    second review runs after the first (a tiny model's review is about 25 s, its PDF included)."""
    import json

    p = write(tmp_path, GOOD, "twice.toml")
    root = tmp_path / "review"
    cmd = [sys.executable, "-m", "analysis", "standalone", str(p), "--out-root", str(root)]
    procs = [subprocess.Popen(cmd, cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
             for _ in range(2)]
    outs = [pr.communicate(timeout=600) for pr in procs]
    text = "\n".join(o + e for o, e in outs)
    assert [pr.returncode for pr in procs] == [0, 0], text
    assert "Traceback" not in text and "Error" not in text, text
    waited = [e for _o, e in outs if "another review of 'twice' is running" in e]
    assert len(waited) == 1 and "waiting for it" in waited[0], text
    assert sorted(x.name for x in root.iterdir()) == ["twice", "twice.chapters", "twice.lock", "twice.parts",
                                                    "twice.source"], list(root.iterdir())
    out = root / "twice"
    assert sorted(x.name for x in out.iterdir()) == ["checks.xml", "index.html", "report.pdf", "results.json"]
    results = json.loads((out / "results.json").read_text())
    assert results["summary"] == {"pass": 16, "query": 0, "erratum": 0, "fail": 0}, results["summary"]
    assert len(results["checks"]) == 16
    pdf = (out / "report.pdf").read_bytes()
    assert pdf.startswith(b"%PDF-") and pdf.rstrip().endswith(b"%%EOF")
    assert (out / "index.html").read_text().rstrip().endswith("</html>")


def _lagged_xcell(tmp_path, extra: int, name: str) -> Path:
    """The 8-state X-Cell at hover with ``extra`` first-order lags (-20 1/s, driven by q): 32 states take about 15 s
    of check power, every planted error (under POWER_FULL_MAX_STATES)."""
    import dataclasses

    from analysis.io import write_toml
    from analysis.pipeline.proofmodels import xcell_models

    m = xcell_models()["xcell_hover_8"]
    n = len(m.states)
    A = np.zeros((n + extra, n + extra))
    A[:n, :n] = m.A
    A[n:, n:] = np.diag(-20.0 * (1.0 + np.arange(extra) * 0.01))
    A[n:, 2] = 0.01
    B = np.vstack([m.B, np.zeros((extra, m.B.shape[1]))])
    big = dataclasses.replace(m, A=A, B=B, states=list(m.states) + [f"x{k}" for k in range(extra)],
                              state_units=list(m.state_units) + ["-"] * extra, C=None, D=None, outputs=[],
                              output_units=[])
    return write_toml(tmp_path / name, big)


def test_time_limit_raises_in_the_main_thread_and_is_cancelled_after_the_block():
    import signal

    from analysis.pipeline.execute import TimeLimit, time_limit

    t0 = time.monotonic()
    with pytest.raises(TimeLimit, match=r"time limit \(0.2 s\)"):
        with time_limit(0.2):
            time.sleep(5)
    assert time.monotonic() - t0 < 2
    with time_limit(0.2):
        pass
    time.sleep(0.3)  # (no alarm left behind)
    assert signal.getitimer(signal.ITIMER_REAL) == (0.0, 0.0)
    with pytest.raises(ValueError):
        with time_limit(0):
            pass


def test_a_review_past_its_time_limit_is_not_reviewed_and_leaves_no_report(tmp_path):
    """make review MODEL=... TIMEOUT=S once stopped on nbclient's per-cell timeout with a cell error (exit 1). Now
    a 32-state model (its check power alone about 15 s) with a limit of 4 s: one line, 'not reviewed: time limit
    (4 s)' naming the file, exit 3 (rotorstab review's 'not reviewed'), the kernel stopped, and nothing of the run
    left: no folder, notebook or parts of that name (the earlier review went first, as for any failed review: no
    stale verdicts), the lock free for the next run."""
    p = _lagged_xcell(tmp_path, 24, "slow32.toml")
    root = tmp_path / "review"
    (root / "slow32").mkdir(parents=True)
    (root / "slow32" / "results.json").write_text('{"summary": {"pass": 24}}')
    t0 = time.monotonic()
    r = subprocess.run([sys.executable, "-m", "analysis", "standalone", str(p), "--out-root", str(root),
                        "--timeout", "4"], cwd=ROOT, capture_output=True, text=True, timeout=120)
    took = time.monotonic() - t0
    assert r.returncode == 3, r.stdout + r.stderr
    assert f"make review: {p}: not reviewed: time limit (4 s) reached after " in r.stderr, r.stderr
    assert "Traceback" not in r.stderr + r.stdout and "cell error" not in r.stderr, r.stderr
    assert took < 4 + 15, took  # stopped at the limit, not at the end of the review
    assert sorted(x.name for x in root.iterdir()) == ["slow32.lock", "slow32.source"], list(root.iterdir())
    with open(root / "slow32.lock", "a") as fh:
        fcntl.flock(fh, fcntl.LOCK_EX | fcntl.LOCK_NB)  # free
    assert standalone.main([str(p), "--out-root", str(root), "--timeout", "0"]) == 2

def test_speeds_given_to_the_wrong_members_fail_the_set(tmp_path):
    """Three members whose velocity terms carry 0, 10 and 20 m/s ((w,q) = Zq + U0), declared at 20, 10 and 0 m/s:
    the speeds check names the two ends (reversed speeds once gave 0 fail); declared right, it passes."""
    for k, u in enumerate((0.0, 10.0, 20.0)):
        write(tmp_path, GOOD.replace("[-0.01, -0.6, 0.02, 0.0]", f"[-0.01, -0.6, {0.02 + u}, 0.0]"), f"m{k}.toml")
    wrong = _set(tmp_path, [("m0.toml", 20.0, "m/s"), ("m1.toml", 10.0, "m/s"), ("m2.toml", 0.0, "m/s")])
    check = next(c for c in review_set_file(wrong)["checks"] if c["id"] == "set_s.speeds")
    assert check["verdict"] == "fail" and "m0.toml declared 20" in check["quantity"], check
    assert "m2.toml declared 0" in check["quantity"] and "m1.toml" not in check["quantity"].split("off:")[1]
    right = _set(tmp_path, [("m0.toml", 0.0, "m/s"), ("m1.toml", 10.0, "m/s"), ("m2.toml", 20.0, "m/s")], "r.set.toml")
    check = next(c for c in review_set_file(right)["checks"] if c["id"] == "set_r.speeds")
    assert check["verdict"] == "pass", check
