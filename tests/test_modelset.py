"""Model sets: reading and refusing set files, trend outliers by leave-one-out, mode tracks by MAC."""

from pathlib import Path

import numpy as np
import pytest

from analysis.io import DataError, LinearModel
from analysis.io import write_toml
from analysis.review.sets import load_set, sign_changes, track_modes, trend_outliers

STATES = ["u", "w", "q", "theta"]
UNITS = ["m/s", "m/s", "rad/s", "rad"]


def _model(V, name):
    """A longitudinal model whose aerodynamic entries vary smoothly with speed V [m/s] (gravity terms at theta0=0)."""
    A = np.array([[-0.02 - 0.004 * V, 0.01 + 0.002 * V, 0.5 + 0.01 * V ** 1.5, -9.8066],
                  [-0.1 - 0.01 * V, -0.8 - 0.02 * V, V, 0.0],
                  [0.05 + 0.003 * V, -0.02 - 0.0005 * V ** 2, -3.0 - 0.05 * V, 0.0],
                  [0.0, 0.0, 1.0, 0.0]])
    return LinearModel(name=name, title=name, A=A, B=np.zeros((4, 0)), states=STATES, inputs=[], state_units=UNITS,
                       input_units=[], source="test", sources={"A": "test"}, units="SI")


def _texts(A):
    return [["0.0" if x == 0 else f"{x:.4f}" for x in r] for r in A]


def write_set(d: Path, speeds, plant=None, unit="m/s", name="s", extra_member=""):
    lines = ['title = "a test sweep"', 'source = "tests/test_modelset.py"']
    for k, V in enumerate(speeds):
        m = _model(V, f"m{k}")
        t = _texts(m.A)
        if plant and k in plant:
            (i, j), f = plant[k]
            t[i][j] = f"{float(t[i][j]) * f:.4f}" if f != 10 else f"{float(t[i][j]) * 10:.3f}"
        write_toml(d / f"m{k}.toml", m, texts={"A": t})
        lines += ["", "[[member]]", f'file = "m{k}.toml"', f"speed = {V}", f'speed_unit = "{unit}"']
    p = d / f"{name}.set.toml"
    p.write_text("\n".join(lines) + "\n" + extra_member)
    return p


@pytest.mark.parametrize("k", [0, 5, 10])
def test_trend_outlier_at_first_middle_last_member(tmp_path, k):
    p = write_set(tmp_path, np.linspace(0, 20, 11), plant={k: ((2, 2), 10)})
    out = trend_outliers(load_set(p))
    assert [(o.member, o.entry) for o in out] == [(f"m{k}.toml", ("q", "q"))]
    o = out[0]
    assert o.error_class == "decimal shift x10" and o.expected == pytest.approx(-3.0 - 0.05 * 2 * k, abs=2e-3)


def test_two_planted_errors_exactly_flagged_and_shuffled_the_same(tmp_path):
    speeds = np.linspace(0, 20, 11)
    p = write_set(tmp_path, speeds, plant={3: ((2, 2), 10), 7: ((0, 0), -1)})
    got = {(o.member, o.entry, o.error_class) for o in trend_outliers(load_set(p))}
    assert got == {("m3.toml", ("q", "q"), "decimal shift x10"), ("m7.toml", ("u", "u"), "sign flip")}
    # the members listed in another order: the same result
    text = p.read_text().split("\n\n[[member]]")
    head, mem = text[0], text[1:]
    rng = np.random.default_rng(1)
    p2 = tmp_path / "shuffled.set.toml"
    p2.write_text(head + "".join("\n\n[[member]]" + mem[i] for i in rng.permutation(len(mem))))
    got2 = {(o.member, o.entry, o.error_class) for o in trend_outliers(load_set(p2))}
    assert got2 == got


def test_clean_sweep_flags_nothing_and_notes_sign_changes(tmp_path):
    ms = load_set(write_set(tmp_path, np.linspace(0, 20, 11)))
    assert trend_outliers(ms) == []
    assert [m.speed for m in ms.members] == sorted(m.speed for m in ms.members)
    sc = sign_changes(ms)
    assert all(s.entry != ("q", "q") for s in sc)


def test_set_of_three_is_valid_set_of_one_refused(tmp_path):
    ms = load_set(write_set(tmp_path, [0.0, 5.0, 10.0]))
    assert len(ms.members) == 3 and ms.shared == STATES
    with pytest.raises(DataError, match="one model: review the model file itself"):
        load_set(write_set(tmp_path, [0.0], name="one"))


def test_speed_units_converted(tmp_path):
    ms = load_set(write_set(tmp_path, [0.0, 10.0, 20.0], unit="kt"))
    assert ms.members[1].speed == pytest.approx(10 * 1852 / 3600)


@pytest.mark.parametrize("extra, match", [
    ('\n[[member]]\nfile = "none.toml"\nspeed = 99.0\nspeed_unit = "m/s"\n', r"member\[4\]\.file.*does not exist"),
    ('\n[[member]]\nfile = "m0.toml"\nspeed = 0.0\nspeed_unit = "m/s"\n', r"repeats the condition of member 1"),
    ('\n[[member]]\nfile = "s.set.toml"\nspeed = 30.0\nspeed_unit = "m/s"\n', r"names the set file itself"),
    ('\n[[member]]\nfile = "m0.toml"\nspeed = 30.0\nspeed_unit = "mph"\n', r"speed_unit.*m/s, kt, ft/s"),
    ('\n[[member]]\nfile = "bad.toml"\nspeed = 30.0\nspeed_unit = "m/s"\n', r"member 4 \(bad.toml\) is invalid"),
])
def test_bad_sets_name_the_set_file_and_member(tmp_path, extra, match):
    (tmp_path / "bad.toml").write_text('title = "x"\n')
    p = write_set(tmp_path, [0.0, 5.0, 10.0], extra_member=extra)
    with pytest.raises(DataError, match=match) as ei:
        load_set(p)
    assert str(p) in str(ei.value)


def test_empty_set_refused(tmp_path):
    p = tmp_path / "e.set.toml"
    p.write_text('title = "t"\nsource = "s"\n')
    with pytest.raises(DataError, match="member"):
        load_set(p)


def test_tracks_follow_eigenvectors_through_a_crossing(tmp_path):
    """Two oscillators whose frequencies cross: sorted by frequency they would swap; tracked by MAC they do not."""
    lines = ['title = "crossing"', 'source = "test"']
    st, un = ["a", "ad", "b", "bd"], ["rad", "rad/s", "rad", "rad/s"]
    for k, V in enumerate(np.linspace(0, 10, 6)):
        w1, w2 = 2.0 + 0.3 * V, 5.0 - 0.3 * V
        A = np.zeros((4, 4))
        A[0, 1] = A[2, 3] = 1.0
        A[1, 0], A[1, 1] = -w1 ** 2, -2 * 0.1 * w1
        A[3, 2], A[3, 3] = -w2 ** 2, -2 * 0.3 * w2
        A[1, 2] = A[3, 0] = 0.01  # a weak coupling
        m = LinearModel(name=f"c{k}", title="c", A=A, B=np.zeros((4, 0)), states=st, inputs=[], state_units=un,
                        input_units=[], source="test", sources={"A": "test"}, units="SI")
        write_toml(tmp_path / f"c{k}.toml", m)
        lines += ["", "[[member]]", f'file = "c{k}.toml"', f"speed = {V}", 'speed_unit = "m/s"']
    p = tmp_path / "c.set.toml"
    p.write_text("\n".join(lines) + "\n")
    tracks = track_modes(load_set(p))
    assert len(tracks) == 2
    for tr in tracks:
        zeta = [-v.real / abs(v) for v in tr.values]
        assert max(zeta) - min(zeta) < 0.02  # each track keeps its damping ratio: 0.1 or 0.3
        w = [abs(v) for v in tr.values]
        assert np.all(np.diff(w) > 0) or np.all(np.diff(w) < 0)  # monotonic through the crossing


def test_command_line_reviews_a_set(tmp_path):
    import json
    import subprocess
    import sys

    p = write_set(tmp_path, np.linspace(0, 20, 11), plant={3: ((2, 2), 10)})
    r = subprocess.run([sys.executable, "-m", "analysis", "review", "--json", str(p)], capture_output=True, text=True)
    assert r.returncode == 1, r.stderr
    d = json.loads(r.stdout)
    assert d["set"] and len(d["members"]) == 11 and d["shared_states"] == STATES
    assert [(o["member"], o["entry"], o["error_class"]) for o in d["outliers"]] == \
        [("m3.toml", ["q", "q"], "decimal shift x10")]
    fail = [c for c in d["checks"] if c["verdict"] == "fail"]
    assert [c["id"] for c in fail] == ["set_s.trend.q.q.m3"] and fail[0]["implied"] == pytest.approx(-3.3, abs=1e-3)
    assert all(len(t["values"]) == 11 for t in d["tracks"])
    bad = tmp_path / "b.set.toml"
    bad.write_text('title = "t"\nsource = "s"\n')
    r = subprocess.run([sys.executable, "-m", "analysis", "review", str(bad)], capture_output=True, text=True)
    assert r.returncode == 2 and "Traceback" not in r.stderr and "member" in r.stderr


def test_models_folder_lists_sets_apart(tmp_path):
    from analysis.pipeline.modelnames import split

    for n in ("a.toml", "b.mat", "s.set.toml", "bad name.set.toml"):
        (tmp_path / n).write_text("")
    ok, bad = split(tmp_path)
    assert [Path(p).name for p in ok] == ["a.toml", "b.mat"] and not bad
    ok, bad = split(tmp_path, sets=True)
    assert [Path(p).name for p in ok] == ["s.set.toml"] and [Path(p).name for p in bad] == ["bad name.set.toml"]
