"""Speed at the scale of a model database: `python benchmarks/bench_scale.py` (run by `make bench`).

In one run, each figure beside today's route (the full re-run of the review on every planted copy) and the goal:

1. a member's review without check power, in-process: :func:`analysis.review.run_checks` and
   :func:`analysis.review.file.review_file` (the command line's function, with the coupling section and the
   requirements), for 8, 12 (proof models), 40, 60 and 120 states (:mod:`largemodels`, generated);
2. check power (:func:`analysis.review.power.check_power`) by the fast route and by the full re-run, and localization
   power (:func:`analysis.review.localization_study`, single errors), with the peak resident memory of the process
   that ran it. Where the full re-run would take minutes it is timed on a seeded sample of planted copies per class
   and extrapolated to the whole study (said so); where the fast route cannot plant every error within the goal
   it samples them (seeded) and prints each fraction with its 95 % Wilson interval (run at 120 states beside the
   complete study, to show both);
3. a generated set of 500 members (50 speeds x 10 weights, each trimmed and linearized by the project's engine)
   through the command line, ``python -m analysis review x.set.toml``;
4. the 50-member X-Cell proof set's chapter (``chapters/set_review.py``, as the Makefile executes it).

Every measurement runs in a process of its own (``--one ...``), so that its peak resident set size
(``ru_maxrss`` from ``wait4``) is its own. CPU time (user + system, from the same ``wait4``) is printed beside wall
time: on a shared machine the wall time is the larger and the less repeatable. Nothing is asserted.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
sys.path.insert(0, str(HERE))
SIZES = (8, 12, 40, 60, 120)
#: Goals [s] of check power per number of states, and of the member review.
POWER_GOAL = {8: 1.0, 12: 1.0, 40: 5.0, 60: 15.0, 120: 60.0}
REVIEW_GOAL = 0.2
#: The full re-run is timed on this many planted copies per class beyond this many states, and extrapolated.
FULL_SAMPLE, FULL_MAX_STATES = 8, 12
#: Planted errors per class of the fast route's sampled study, beside the complete one (120 states: about 19 000).
FAST_SAMPLES = {120: 2000}
#: One BLAS thread per process: the per-core figures a process pool over members would get (a multithreaded
#: OpenBLAS on a shared, loaded machine spends more time in contention than in the eigensolver of a 120-state A).
ENV = dict(os.environ, OPENBLAS_NUM_THREADS="1", OMP_NUM_THREADS="1", MKL_NUM_THREADS="1")


def model(n: int):
    """The benchmark's model of ``n`` states: a proof model for 8 and 12, else generated."""
    if n == 8:
        from analysis.pipeline.proofmodels import xcell_printed

        return xcell_printed()["xcell_10mps_8_4d.toml"][0]
    from largemodels import rotor_state_model

    return rotor_state_model(n)


def _clock():
    return time.process_time(), time.perf_counter()


def _since(t):
    c, w = _clock()
    return {"cpu": c - t[0], "wall": w - t[1]}


# ------------------------------------------------------------------------------------------- one measurement
def one_review(n: int) -> dict:
    from analysis.io import write_toml
    from analysis.review import run_checks
    from analysis.review.file import review_file

    m = model(n)
    run_checks(m)
    best = None
    for _ in range(5):
        t = _clock()
        run_checks(m)
        d = _since(t)
        best = d if best is None or d["cpu"] < best["cpu"] else best
    with tempfile.TemporaryDirectory() as tmp:
        p = write_toml(Path(tmp) / f"m{n}.toml", m, extra={"rotor_rotation": m.rotor_rotation})
        review_file(p)
        bf = None
        for _ in range(3):
            t = _clock()
            review_file(p)
            d = _since(t)
            bf = d if bf is None or d["cpu"] < bf["cpu"] else bf
    return {"run_checks": best, "review_file": bf}


def one_power(n: int, route: str, samples: int | None) -> dict:
    from analysis.review.power import check_power, wilson

    m = model(n)
    t = _clock()
    r = check_power(m, route=route, samples=samples, seed=1)
    out = _since(t)
    out["planted"] = sum(k for k, _ in r.per_class.values())
    out["sampled"] = dict(getattr(r, "sampled", None) or {})
    out["population"] = sum(p for p, _ in out["sampled"].values()) if out["sampled"] else out["planted"]
    out["classes"] = {c: [inj, det, loc, wilson(det, inj), wilson(loc, inj)]
                      for c, (inj, det, loc, *_) in r.localization.items()}
    return out


def one_full_extrapolated(n: int, k: int) -> dict:
    """The full re-run timed on ``k`` seeded planted copies per class, extrapolated class by class."""
    import numpy as np

    from analysis.review.power import FastPower, materialize, planted_errors
    from analysis.review.trimfit import trim_memo

    m = model(n)
    with trim_memo():  # as check_power's full route runs
        t0 = _clock()
        fp = FastPower(m)
        base = _since(t0)
        every = planted_errors(m)
        rng = np.random.default_rng(1)
        total_cpu, total_wall, tried = base["cpu"], base["wall"], 0
        for c in dict.fromkeys(p.cls for p in every):
            pop = [p for p in every if p.cls == c]
            pick = [pop[i] for i in sorted(rng.choice(len(pop), size=min(k, len(pop)), replace=False))]
            t = _clock()
            for p in pick:
                fp.full(materialize(m, p))
            d = _since(t)
            total_cpu += d["cpu"] / len(pick) * len(pop)
            total_wall += d["wall"] / len(pick) * len(pop)
            tried += len(pick)
    # today's check_power holds every planted copy of A at once (the list analysis.review.injections returns)
    return {"cpu": total_cpu, "wall": total_wall, "planted": len(every), "timed": tried,
            "copies_bytes": len(every) * m.A.nbytes}


def one_localization(n: int) -> dict:
    from analysis.review import localization_study

    m = model(n)
    t = _clock()
    s = localization_study(m, 1)
    out = _since(t)
    out.update(injected=s.injected, exact=s.exact)
    return out


def _weight_sweep(d: Path, speeds, factors) -> Path:
    """A set file of X-Cell members at every speed x weight, each trimmed (by continuation in speed) and
    linearized by the project's engine, rotor states eliminated, printed to four decimals."""
    import numpy as np

    from analysis.io import LinearModel
    from analysis.helicopter.linmodel import linearize_full, quasi_static_reduction
    from analysis.io import write_toml
    from analysis.pipeline.proofmodels import printed
    from analysis.helicopter.trim import continuation, level_flight
    from analysis.helicopter.xcell import Helicopter, load_params

    base = load_params("xcell60")
    lines = ['title = "X-Cell 60, level flight, speed x weight (generated for the benchmark)"',
             'source = "benchmarks/bench_scale.py"']
    for f in factors:
        params = load_params("xcell60", m=base.m * f)
        heli = Helicopter(params)
        cont = continuation(level_flight(), heli, [float(v) for v in speeds])
        for tr in cont.results:
            V = float(tr.problem.condition.V)
            red = quasi_static_reduction(linearize_full(tr, heli))
            texts = {"A": printed(red.A, "4d"), "B": printed(red.B, "4d")}
            name = f"m_{f:.3f}_{V:06.3f}.toml"
            m = LinearModel(name=name, title=f"X-Cell 60, {f:.3f} x weight, {V:g} m/s",
                            A=np.array([[float(t) for t in r] for r in texts["A"]]),
                            B=np.array([[float(t) for t in r] for r in texts["B"]]), states=list(red.states),
                            inputs=list(red.inputs), state_units=list(red.state_units),
                            input_units=list(red.input_units), source="benchmarks/bench_scale.py",
                            sources={"A": "generated", "B": "generated"}, units="SI",
                            rotor_rotation="counter-clockwise" if params.rotation > 0 else "clockwise")
            write_toml(d / name, m, extra={"rotor_rotation": m.rotor_rotation}, texts=texts)
            lines += ["", "[[member]]", f'file = "{name}"', f"speed = {V!r}", 'speed_unit = "m/s"',
                      f"weight = {params.m * params.g!r}", 'weight_unit = "N"']
    p = d / "sweep500.set.toml"
    p.write_text("\n".join(lines) + "\n")
    return p


def _child(cmd, env=None, cwd=None) -> dict:
    t0 = time.perf_counter()
    proc = subprocess.Popen(cmd, env=env, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    out, err = proc.communicate()
    # (communicate has reaped the child: its usage is in RUSAGE_CHILDREN, read as a difference by the caller)
    return {"wall": time.perf_counter() - t0, "status": proc.returncode, "stdout": out.decode(), "stderr": err.decode()}


def one_set500() -> dict:
    import resource

    with tempfile.TemporaryDirectory(prefix="bench-set500-") as tmp:
        d = Path(tmp)
        t = _clock()
        p = _weight_sweep(d, [20.0 * k / 49 for k in range(50)],
                          [0.90 + 0.02 * k for k in range(10)])
        gen = _since(t)
        members = p.read_text().count("[[member]]")
        r0 = resource.getrusage(resource.RUSAGE_CHILDREN)
        res = _child([sys.executable, "-m", "analysis", "review", str(p)], cwd=ROOT)
        r1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    first = res["stdout"].splitlines()[:1]
    return {"members": members, "generate": gen, "wall": res["wall"],
            "cpu": (r1.ru_utime + r1.ru_stime) - (r0.ru_utime + r0.ru_stime), "rss": r1.ru_maxrss / 1024,
            "status": res["status"], "summary": first[0] if first else res["stderr"][-300:]}


def one_chapter() -> dict:
    import resource

    from analysis.pipeline.proofmodels import export_proof

    with tempfile.TemporaryDirectory(prefix="bench-chapter-") as tmp:
        d = Path(tmp)
        export_proof(d / "models")
        sf = d / "models" / "xcell_sweep.set.toml"
        env = dict(os.environ, ROTORSTAB_MODEL=str(sf), ROTORSTAB_CHAPTER_ID="set_xcell_sweep")
        out = d / "chapters" / "92_set_xcell_sweep.ipynb"
        out.parent.mkdir()
        r0 = resource.getrusage(resource.RUSAGE_CHILDREN)
        res = _child([sys.executable, "-m", "analysis.pipeline.execute", str(ROOT / "chapters" / "set_review.py"),
                      str(out), "--timeout", "600"], env=env, cwd=ROOT)
        r1 = resource.getrusage(resource.RUSAGE_CHILDREN)
        size = out.stat().st_size if out.exists() else 0
    return {"wall": res["wall"], "cpu": (r1.ru_utime + r1.ru_stime) - (r0.ru_utime + r0.ru_stime),
            "status": res["status"], "notebook_bytes": size, "stderr": res["stderr"][-300:]}


def one(args) -> dict:
    kind = args[0]
    if kind == "review":
        return one_review(int(args[1]))
    if kind == "power":
        return one_power(int(args[1]), args[2], None if args[3] == "-" else int(args[3]))
    if kind == "full-extrapolated":
        return one_full_extrapolated(int(args[1]), int(args[2]))
    if kind == "localization":
        return one_localization(int(args[1]))
    if kind == "set500":
        return one_set500()
    if kind == "chapter":
        return one_chapter()
    raise SystemExit(f"unknown measurement {kind}")


# ------------------------------------------------------------------------------------------- the table
def run(*args) -> dict:
    """One measurement in its own process: its result, its peak RSS [MiB] and its CPU time from wait4."""
    t0 = time.perf_counter()
    proc = subprocess.Popen([sys.executable, __file__, "--one", *map(str, args)], stdout=subprocess.PIPE, cwd=ROOT,
                            env=ENV)
    out = proc.stdout.read()
    _, status, usage = os.wait4(proc.pid, 0)
    proc.stdout.close()
    if os.waitstatus_to_exitcode(status) != 0:
        return {"error": f"exit status {os.waitstatus_to_exitcode(status)}"}
    res = json.loads(out.decode().strip().splitlines()[-1])
    res["process"] = {"rss_mib": usage.ru_maxrss / 1024, "cpu": usage.ru_utime + usage.ru_stime,
                      "wall": time.perf_counter() - t0}
    return res


def fmt(d) -> str:
    return f"{d['cpu']:8.3f} s CPU {d['wall']:8.3f} s wall"


def main():
    print(f"{os.cpu_count()} cores; load average {os.getloadavg()[0]:.1f} (wall times on a shared machine exceed "
          "CPU times); one BLAS thread per process\n", flush=True)
    print("1. a member's review without check power, in-process (best of 5; review_file best of 3), goal "
          f"<= {REVIEW_GOAL} s", flush=True)
    rate = {}
    for n in SIZES:
        r = run("review", n)
        if "error" in r:
            print(f"  {n:4d} states: {r['error']}")
            continue
        rate[n] = 1.0 / r["review_file"]["cpu"]
        print(f"  {n:4d} states: run_checks {fmt(r['run_checks'])};  review_file {fmt(r['review_file'])}", flush=True)
    print("\n2. check power (all planted errors; per class: injected, detected, localized exactly) and peak RSS of "
          "the process", flush=True)
    for n, samples in [(n, None) for n in SIZES] + [(n, k) for n, k in FAST_SAMPLES.items()]:
        fast = run("power", n, "fast", samples if samples else "-")
        if samples:
            full_s = "as above"
        elif n <= FULL_MAX_STATES:
            full = run("power", n, "full", "-")
            same = "same result" if full.get("classes") == fast.get("classes") else "RESULTS DIFFER"
            full_s = f"{fmt(full)}, {full['process']['rss_mib']:.0f} MiB ({same})"
        else:
            full = run("full-extrapolated", n, FULL_SAMPLE)
            full_s = (f"{fmt(full)} extrapolated from {full['timed']} of {full['planted']} copies; its list of planted "
                      f"copies alone holds {full['copies_bytes'] / 2 ** 30:.2f} GiB")
        print(f"  {n:4d} states, goal {POWER_GOAL[n]:g} s: fast route {fmt(fast)}, {fast['process']['rss_mib']:.0f} MiB"
              f" ({fast['planted']} planted" + (f", SAMPLED: {samples} per class of {fast['population']}" if samples
                                                 else "") + ")", flush=True)
        print(f"        today's route (full re-run per copy): {full_s}", flush=True)
        for c, (inj, det, loc, wd, wl) in fast["classes"].items():
            ci = (f"  detected {100 * wd[0]:.1f}-{100 * wd[1]:.1f} %, localized {100 * wl[0]:.1f}-{100 * wl[1]:.1f} %"
                  " (95 % Wilson)") if samples and inj < fast["sampled"].get(c, (inj,))[0] else \
                " (every one planted)" if samples else ""
            print(f"        {c}: {inj}, {det}, {loc}{ci}")
    print("\n   localization power, single errors in the gravity and kinematic entries (localization_study k=1):",
          flush=True)
    for n in SIZES:
        r = run("localization", n)
        print(f"  {n:4d} states, goal {POWER_GOAL[n]:g} s: {fmt(r)}, {r['process']['rss_mib']:.0f} MiB "
              f"({r['exact']}/{r['injected']} localized exactly)", flush=True)
    print("\n3. a generated set of 500 members (50 speeds x 10 weights) through the command line, goal <= 300 s",
          flush=True)
    r = run("set500")
    print(f"  {r['members']} members (generated in {fmt(r['generate'])}, not counted); python -m analysis review "
          f"x.set.toml: {fmt(r)}, peak RSS {r['rss']:.0f} MiB, exit status {r['status']} "
          f"({r['members'] / r['cpu']:.1f} members/s per core)\n  {r['summary']} (the generated set records no "
          "findings: each weight's hover member breaks its trend, as the proof set's [errata] records, and every "
          "member's Mw sign check fails, as the proof models' [errata] record)", flush=True)
    print("\n4. the 50-member X-Cell proof set's chapter (chapters/set_review.py executed as the Makefile does), "
          "goal <= 60 s", flush=True)
    r = run("chapter")
    print(f"  {fmt(r)} (kernel start included), exit status {r['status']}, notebook "
          f"{r['notebook_bytes'] / 1e6:.2f} MB" + (f"\n  {r['stderr']}" if r["status"] else ""), flush=True)
    if rate:
        print("\nthroughput per core (review_file, no check power): " +
              ", ".join(f"{n} states {v:.0f} models/s" for n, v in rate.items()))


if __name__ == "__main__":
    if len(sys.argv) > 1 and sys.argv[1] == "--one":
        print(json.dumps(one(sys.argv[2:])))
    else:
        main()
