"""Benchmark of the report build: `python benchmarks/bench_report.py` (run by `make bench`).

In one run, on copies of the textbook chapters in a temporary folder (the working tree is not touched; the model
review chapters are left out so that both routes build the same chapters):
a clean `make -j2 report` (with .venv present) from empty caches, then after `make clean` (which keeps the
content-addressed formula and front-matter caches in CACHE), a no-op `make report`, one chapter edited (a sentence appended to
``07_r50_hover.py``) then `make report` (HTML, PDF and results.json all current), and the naive route,
`jupytext --to ipynb` + `jupyter nbconvert --execute --to html --no-input` per chapter (HTML only, no checks, no
PDF), serially. Prints each wall time, the peak resident memory of the largest process of each, and the ratios.
Nothing is asserted (the goals: edit <= 8 s, clean -j2 <= 20 s, no-op < 0.3 s).
"""

import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
VENV_BIN = Path(sys.executable).parent
EDITED = "07_r50_hover"


def run(cmd, cwd, env=None):
    """Wall time [s] and peak RSS [MiB] of the largest process of ``cmd`` (and its children)."""
    t0 = time.perf_counter()
    proc = subprocess.Popen(cmd, cwd=cwd, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    _, status, usage = os.wait4(proc.pid, 0)
    wall = time.perf_counter() - t0
    err = proc.stderr.read().decode()
    proc.stderr.close()
    if os.waitstatus_to_exitcode(status) != 0:
        raise SystemExit(f"{' '.join(map(str, cmd))} failed:\n{err[-2000:]}")
    return wall, usage.ru_maxrss / 1024


def main():
    with tempfile.TemporaryDirectory(prefix="bench-report-") as tmp:
        tmp = Path(tmp)
        chapters = tmp / "chapters"
        shutil.copytree(ROOT / "chapters", chapters)
        (tmp / "no-models").mkdir()
        # the textbook chapters alone (no model reviews), the same chapters as the naive route below
        make = ["make", "-C", str(ROOT), f"CH={chapters}", f"B={tmp / 'build'}",
                f"MODELS={tmp / 'no-models'}", f"CACHE={tmp / 'cache'}"]
        rows = []
        cold = run(make + ["-j2", "report"], ROOT)
        rows.append(("clean make -j2 report, empty caches", *cold))
        shutil.rmtree(tmp / "build")  # make clean: build/ goes, the formula cache (CACHE) stays
        clean = run(make + ["-j2", "report"], ROOT)
        rows.append(("make clean; make -j2 report", *clean))
        noop = min(run(make + ["report"], ROOT) for _ in range(3))
        rows.append(("no-op make report", *noop))
        src = chapters / f"{EDITED}.py"
        src.write_text(src.read_text() + "\n# %% [markdown]\n# An edited sentence.\n")
        edit = run(make + ["report"], ROOT)
        rows.append((f"{EDITED} edited, make report", *edit))

        naive_dir = tmp / "naive"
        naive_dir.mkdir()
        env = {**os.environ, "PATH": f"{VENV_BIN}{os.pathsep}{os.environ['PATH']}"}
        naive_total, naive_one, naive_rss = 0.0, 0.0, 0.0
        for s in sorted(chapters.glob("[0-9]*.py")):
            nb = naive_dir / (s.stem + ".ipynb")
            t1, m1 = run([VENV_BIN / "jupytext", "--quiet", "--to", "ipynb", "-o", nb, s], tmp, env)
            t2, m2 = run([VENV_BIN / "jupyter", "nbconvert", "--execute", "--to", "html", "--no-input", nb], tmp, env)
            naive_total += t1 + t2
            naive_rss = max(naive_rss, m1, m2)
            if s.stem == EDITED:
                naive_one = t1 + t2
        rows.append(("naive route, all chapters (HTML only)", naive_total, naive_rss))
        rows.append((f"naive route, {EDITED} alone (HTML only)", naive_one, naive_rss))

    print(f"{'report build':44s} {'wall [s]':>9s} {'peak RSS [MiB]':>15s}")
    for name, t, m in rows:
        print(f"{name:44s} {t:9.2f} {m:15.0f}")
    print(f"ratio clean -j2 / naive all chapters:        {clean[0] / naive_total:6.2f}  (goal: < 1, and <= 20 s)")
    print(f"ratio clean -j2, empty caches / naive:       {cold[0] / naive_total:6.2f}")
    print(f"ratio one chapter edited / naive that chapter: {edit[0] / naive_one:6.2f}  (goal: <= 2, and <= 8 s)")
    print(f"no-op:                                       {noop[0]:6.2f} s (goal: < 0.3 s)")


if __name__ == "__main__":
    main()
