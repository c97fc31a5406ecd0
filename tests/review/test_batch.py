"""A run over many members (analysis.review.batch): the same records whatever the route (this process, a process
pool, a Dask LocalCluster), resumable results, machinery failures that are never verdicts, progress."""

import io
import json
import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from analysis.pipeline.proofmodels import export_proof
from analysis.review import batch
from analysis.review.batch import Run, execute, exit_status, plan, read_records, review_member
from analysis.review.file import review_file, review_set_file
from analysis.review.progress import Progress

ROOT = Path(__file__).resolve().parents[2]
pytestmark = pytest.mark.xdist_group("batch")  # (one export of the proof models for the module)


@pytest.fixture(scope="module")
def proof(tmp_path_factory):
    d = tmp_path_factory.mktemp("proof")
    export_proof(d)
    bad = d / "bad.toml"
    bad.write_text('title = "no matrices"\n')
    return d


@pytest.fixture(scope="module")
def small(proof):
    """Two model files, a 3-member set, a file refused: the fast routes' inputs."""
    return [str(proof / n) for n in ("r50_hover.toml", "xcell_hover_8_4d.toml", "xcell_cut3.set.toml", "bad.toml")]


def run_files(files, out=None, resume=False, review=review_member, power=False, **route):
    units, extra = plan(batch._expand(files, None), power=power)
    return execute(Run(units, extra, out=out, resume=resume), review=review, **route)


@pytest.fixture(scope="module")
def serial(small, tmp_path_factory):
    out = tmp_path_factory.mktemp("serial") / "results.jsonl"
    return run_files(small, out=out), out.read_bytes()


def test_records_of_a_run(serial, small):
    recs, text = serial
    kinds = [(r["kind"], Path(r["file"]).name, r["status"]) for r in recs]
    assert kinds == [("model", "r50_hover.toml", "reviewed"), ("model", "xcell_hover_8_4d.toml", "reviewed"),
                     ("set member", "m00.toml", "reviewed"), ("set member", "m21.toml", "reviewed"),
                     ("set member", "m42.toml", "reviewed"), ("set", "xcell_cut3.set.toml", "reviewed"),
                     ("model", "bad.toml", "refused")]
    assert "bad.toml" in recs[-1]["reason"] and "A" in recs[-1]["reason"]
    assert text.decode().splitlines() == [json.dumps(r, separators=(",", ":")) for r in recs]
    assert all(len(r["sha256"]) == 64 for r in recs[:-1])
    assert exit_status(recs) == 2  # a member refused


def test_records_carry_the_single_file_reviews(serial, small):
    recs, _ = serial
    one = review_file(small[0])
    assert recs[0]["counts"] == one["counts"] and [c["id"] for c in recs[0]["checks"]] == [c["id"] for c in
                                                                                         one["checks"]]
    assert recs[0]["failed"] == [c for c in one["checks"] if c["verdict"] == "fail"]
    st = review_set_file(small[2])
    assert recs[5]["counts"] == st["counts"] and recs[5]["members"] == st["members"]
    assert [(c["id"], c["verdict"]) for c in recs[5]["checks"]] == [(c["id"], c["verdict"]) for c in st["checks"]]
    assert recs[5]["members_sha256"] == [r["sha256"] for r in recs[2:5]]


def test_a_process_pool_gives_the_same_file(serial, small, tmp_path):
    _, text = serial
    run_files(small, out=tmp_path / "pool.jsonl", jobs=2)
    assert (tmp_path / "pool.jsonl").read_bytes() == text


@pytest.mark.slow  # (a LocalCluster's start: seconds; the three routes on the proof models are below, slow too)
def test_dask_gives_the_same_file(serial, small, tmp_path):
    pytest.importorskip("distributed")
    _, text = serial
    run_files(small, out=tmp_path / "dask.jsonl", jobs=2, dask="local")
    assert (tmp_path / "dask.jsonl").read_bytes() == text


def test_resume_after_a_kill_gives_the_same_file(serial, small, tmp_path):
    recs, text = serial
    out = tmp_path / "results.jsonl"
    # as a killed run leaves it: some records in the order they finished, the last line cut short
    lines = text.decode().splitlines()
    out.write_text("\n".join([lines[3], lines[0], lines[2]]) + "\n" + lines[1][:40])
    seen = []

    def counting(unit):
        seen.append(Path(unit.file).name)
        return review_member(unit)

    run_files(small, out=out, resume=True, review=counting)
    assert out.read_bytes() == text
    assert seen == ["xcell_hover_8_4d.toml", "m42.toml", "bad.toml"]  # those kept were not reviewed again


def test_resume_reviews_a_changed_file_again(small, tmp_path):
    d = tmp_path / "m"
    d.mkdir()
    f = d / "r50_hover.toml"
    shutil.copy(small[0], f)
    out = tmp_path / "results.jsonl"
    first = run_files([str(f)], out=out)
    f.write_text(f.read_text() + "\n# a comment\n")  # (other bytes, the same model)
    seen = []
    again = run_files([str(f)], out=out, resume=True, review=lambda u: seen.append(u) or review_member(u))
    assert len(seen) == 1 and again[0]["sha256"] != first[0]["sha256"]
    assert len(read_records(out)) == 1


def test_check_power_past_a_tiny_time_limit_is_not_reviewed(proof):
    # check power on the 12-state X-Cell takes a second or more; its limit is a tenth of one: its worker is killed
    recs = run_files([str(proof / "xcell_hover_12.toml")], power=True, jobs=1, timeout=0.1)
    assert recs[0]["status"] == "not reviewed" and recs[0]["reason"].startswith("time limit (0.1 s)")
    assert "verdict" not in recs[0] and "counts" not in recs[0]  # never a pass
    assert exit_status(recs) == batch.NOT_REVIEWED


def _hangs_on_r50(unit):
    """A work unit that hangs on one member, after writing its process id beside it."""
    if unit.file.endswith("r50_hover.toml"):
        Path(unit.file + ".pid").write_text(str(os.getpid()))
        time.sleep(600)
    return review_member(unit)


def test_past_the_time_limit_the_work_stops_and_the_rest_goes_on(small, tmp_path):
    r50 = tmp_path / "r50_hover.toml"
    shutil.copy(small[0], r50)
    recs = run_files([str(r50)] + small[1:3], jobs=1, timeout=2, review=_hangs_on_r50)
    assert recs[0]["status"] == "not reviewed" and recs[0]["reason"].startswith("time limit (2 s)")
    assert [r["status"] for r in recs[1:]] == ["reviewed"] * 5  # in a new worker
    with pytest.raises(ProcessLookupError):  # the hung worker is gone, not left to run
        os.kill(int((tmp_path / "r50_hover.toml.pid").read_text()), 0)


def _dies_on_r50(unit):
    """A work unit whose process dies on one member (as one killed by the system for its memory)."""
    if unit.file.endswith("r50_hover.toml"):
        os._exit(7)
    return review_member(unit)


def test_a_worker_that_dies_is_not_a_verdict(small):
    recs = run_files(small[:3], jobs=2, review=_dies_on_r50)
    assert recs[0]["status"] == "not reviewed" and recs[0]["reason"] == "worker died (exit status 7)"
    assert [r["status"] for r in recs[1:]] == ["reviewed"] * 5
    assert exit_status(recs) == 3


def test_a_set_with_a_member_not_reviewed_is_not_reviewed(proof):
    def dies(unit):  # (in this process: the record the pool makes of a dead worker)
        if unit.file.endswith("m21.toml"):
            return batch.not_reviewed(unit, "worker died (signal SIGKILL)")
        return review_member(unit)

    recs = run_files([str(proof / "xcell_cut3.set.toml")], review=dies)
    assert [r["status"] for r in recs] == ["reviewed", "not reviewed", "reviewed", "not reviewed"]
    assert "1 of its 3 members not reviewed" in recs[-1]["reason"] and "m21.toml" in recs[-1]["reason"]


def test_command_line_run(small, tmp_path):
    lst = tmp_path / "models.txt"
    rel = os.path.relpath(small[0], tmp_path)
    lst.write_text(f"# the models\n{rel}\n\n{small[2]}\n")
    out, table = tmp_path / "r.jsonl", tmp_path / "checks.jsonl"
    r = subprocess.run([sys.executable, "-m", "analysis", "review", "--from-list", str(lst), "--out", str(out),
                        "--table", str(table), "--progress-every", "2"], capture_output=True, text=True, cwd=ROOT)
    assert r.returncode == 0, r.stderr
    assert r.stdout.startswith("5 members: 0 fail, 0 query, 2 erratum, 3 pass, 0 refused, 0 not reviewed")
    assert r.stderr.splitlines()[0].startswith("[review] 2/5 members, ")
    assert r.stderr.splitlines()[-1].endswith("none left: 0 with failed checks, 0 refused, 0 not reviewed")
    recs = read_records(out)
    rows = [json.loads(ln) for ln in table.read_text().splitlines()]
    assert len(rows) == sum(len(x["checks"]) for x in recs)
    assert rows[0]["file"] == recs[0]["file"] and rows[0]["check"] == recs[0]["checks"][0]["id"]
    s = subprocess.run([sys.executable, "-m", "analysis", "review", "--out", str(out), "--summary"],
                       capture_output=True, text=True, cwd=ROOT)
    assert s.returncode == 0 and s.stdout.splitlines()[0] == r.stdout.splitlines()[0]
    # dask is not imported off its route
    chk = subprocess.run([sys.executable, "-c", "import sys; from analysis.review.batch import main; "
                          f"main([{small[0]!r}, '--out', {str(tmp_path / 'x.jsonl')!r}]); "
                          "print(sorted(m for m in ('dask', 'distributed') if m in sys.modules))"],
                         capture_output=True, text=True, cwd=ROOT)
    assert chk.stdout.splitlines()[-1] == "[]", chk.stderr


@pytest.mark.parametrize("argv, msg", [(["--resume", "x.toml"], "--resume reads the results file of --out"),
                                       (["--jobs", "0", "x.toml"], "--jobs must be 1 or more"),
                                       (["--timeout", "-1", "x.toml"], "--timeout must be a positive")])
def test_usage_errors(argv, msg, capsys):
    with pytest.raises(SystemExit) as e:
        batch.main(argv)
    assert e.value.code == 2 and msg in capsys.readouterr().err


def test_a_failed_check_is_exit_status_1(proof, tmp_path):
    recs = run_files([str(proof / "xcell_sweep_planted.set.toml")])
    assert any(r["failed"] for r in recs if r["status"] == "reviewed")
    assert exit_status(recs) == 1


class _Tty(io.StringIO):
    def isatty(self):
        return True


def test_progress_lines_and_bar():
    plain = io.StringIO()
    with Progress(5, every=2, stream=plain) as p:
        for rec in [{"status": "reviewed", "failed": []}, {"status": "reviewed", "failed": [{"id": "x"}]},
                    {"status": "refused"}, {"status": "not reviewed"}, {"status": "reviewed", "failed": []}]:
            p.advance(rec)
    lines = plain.getvalue().splitlines()
    assert [ln.split(" members")[0] for ln in lines] == ["[review] 2/5", "[review] 4/5", "[review] 5/5"]
    assert lines[-1].endswith("none left: 1 with failed checks, 1 refused, 1 not reviewed")
    tty = _Tty()
    with Progress(2, stream=tty) as p:
        p.advance({"status": "reviewed", "failed": []})
        p.advance({"status": "not reviewed"})
    assert "2/2" in tty.getvalue() and "1 not reviewed" in tty.getvalue() and "\x1b[" in tty.getvalue()


@pytest.mark.slow
def test_three_routes_agree_on_the_proof_models_and_the_50_member_set(proof, tmp_path):
    pytest.importorskip("distributed")
    files = sorted(str(p) for p in proof.iterdir() if p.name.endswith((".toml", ".mat")) and p.name != "bad.toml")
    assert any(f.endswith("xcell_sweep.set.toml") for f in files)
    serial = run_files(files, out=tmp_path / "serial.jsonl")
    assert sum(r["kind"] == "set member" for r in serial) >= 100  # the 50-member sweep and its planted copy
    run_files(files, out=tmp_path / "pool.jsonl", jobs=2)
    run_files(files, out=tmp_path / "dask.jsonl", jobs=2, dask="local")
    text = (tmp_path / "serial.jsonl").read_bytes()
    assert (tmp_path / "pool.jsonl").read_bytes() == text and (tmp_path / "dask.jsonl").read_bytes() == text


@pytest.mark.slow
def test_a_run_killed_and_resumed_gives_the_file_of_one_run(proof, tmp_path):
    cmd = [sys.executable, "-m", "analysis", "review", str(proof / "xcell_sweep.set.toml"), "--out"]
    subprocess.run(cmd + [str(tmp_path / "whole.jsonl")], capture_output=True, cwd=ROOT)
    out = tmp_path / "killed.jsonl"
    proc = subprocess.Popen(cmd + [str(out)], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, cwd=ROOT)
    while proc.poll() is None and (not out.exists() or out.read_text().count("\n") < 10):
        time.sleep(0.02)
    proc.send_signal(signal.SIGKILL)
    proc.wait()
    assert subprocess.run(cmd + [str(out), "--resume"], capture_output=True, cwd=ROOT).returncode == 0
    assert out.read_bytes() == (tmp_path / "whole.jsonl").read_bytes()


@pytest.mark.slow
def test_dask_time_limit_restarts_the_worker(proof):
    pytest.importorskip("distributed")
    recs = run_files([str(proof / "xcell_hover_12.toml"), str(proof / "r50_hover.toml")], power=True, jobs=1,
                     dask="local", timeout=0.1)
    assert recs[0]["status"] == "not reviewed" and recs[0]["reason"].startswith("time limit (0.1 s)")


def _raises_on_r50(unit):
    """A work unit with a bug on one member."""
    if unit.file.endswith("r50_hover.toml"):
        raise ZeroDivisionError("a bug")
    return review_member(unit)


@pytest.mark.parametrize("jobs", [1, 2])
def test_an_error_of_the_tool_is_not_reviewed_alike_in_both_routes(small, jobs):
    recs = run_files(small[:2], jobs=jobs, review=_raises_on_r50)
    assert recs[0]["status"] == "not reviewed"
    assert recs[0]["reason"].startswith("error of the tool: ZeroDivisionError: a bug at test_batch.py:")
    assert recs[1]["status"] == "reviewed"


def test_rotorstab_review_power_prints_check_powers_progress_on_stderr_only(monkeypatch, capsys):
    """`rotorstab review FILE --power`: check power's progress lines (a 200-state model's took 76 s in silence) go to
    stderr as `[review] <file>: check power: ...`; stdout (here --json) is unchanged by them; silent by default for a
    small model (the first line only after 5 s)."""
    from analysis.review import file

    model = str(ROOT / "analysis" / "data" / "r50_hover.toml")
    monkeypatch.delenv("ROTORSTAB_PROGRESS", raising=False)
    assert file.main([model, "--power", "--json"]) == 0
    quiet_out, quiet_err = capsys.readouterr()
    assert "check power" not in quiet_err, quiet_err
    monkeypatch.setenv("ROTORSTAB_PROGRESS_SECONDS", "0")
    assert file.main([model, "--power", "--json"]) == 0
    out, err = capsys.readouterr()
    assert "[review] r50_hover.toml: check power: 1/" in err and "[review] r50_hover.toml: check power of B: " in err
    assert "planted errors" not in out and json.loads(out) == json.loads(quiet_out)
