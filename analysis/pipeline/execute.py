"""Execute one chapter (jupytext percent source) into a notebook with nbclient, recording checks and dependencies.

Usage::

    python -m analysis.pipeline.execute chapters/07_r50_hover.py build/chapters/07_r50_hover.ipynb [--timeout 600]

Writes, beside the output notebook: ``<stem>.checks.json`` (the chapter's checks), ``<stem>.d`` (a make fragment
listing the data files the chapter read). On a cell error the partly executed notebook is kept as
``<stem>.failed.ipynb`` and the exit status is 1; the output notebook is only written on success.

SIGINT (Ctrl-C) or SIGTERM (``timeout``, CI cancel, ``kill``) during execution stops the kernel, removes the
temporary files of the run (the kernel's socket folder, the partial checks and dependency lists), prints one line
and exits with 128 + the signal number (130, 143); nothing of the interrupted run is left as output.
"""

from __future__ import annotations

import argparse
import contextlib
import json
import os
import re
import signal
import sys
import time
from pathlib import Path

from analysis.base.checks import CHECKS_OUT_ENV, VERDICTS, load_checks
from analysis.io import DEPS_OUT_ENV
from analysis.pipeline.manifest import chapter_inputs
from analysis.review.progress import PROGRESS_ENV

__all__ = ["CHAPTER_ID_ENV", "CHAPTER_MODEL_ENV", "Interrupted", "TimeLimit", "chapter_env", "chapter_id",
           "execute_chapter", "handle_interrupts", "main", "scoped_environ", "time_limit"]


class Interrupted(BaseException):
    """SIGINT or SIGTERM arrived during execution (a BaseException: no ``except Exception`` swallows it).

    Attributes
    ----------
    signum : int
        The signal number; the process exits with ``128 + signum``.
    """

    def __init__(self, signum: int):
        super().__init__(signal.Signals(signum).name)
        self.signum = signum


class TimeLimit(Interrupted):
    """The time limit of :func:`time_limit` passed (SIGALRM): the execution stops as on an interrupt (kernel
    stopped, the run's partial files removed), and the caller that set the limit says so.

    Attributes
    ----------
    seconds : float
        The limit [s].
    """

    def __init__(self, seconds: float):
        BaseException.__init__(self, f"time limit ({seconds:g} s)")
        self.signum = signal.SIGALRM
        self.seconds = seconds


@contextlib.contextmanager
def time_limit(seconds: float):
    """Within the block, :class:`TimeLimit` is raised in the main thread once ``seconds`` have passed (a
    one-shot ``ITIMER_REAL`` timer; cancelled, and the previous SIGALRM handler restored, after the block).

    Parameters
    ----------
    seconds : float
        The limit [s], positive.

    Yields
    ------
    None
        Control to the block.
    """
    if not seconds > 0:
        raise ValueError(f"a time limit must be positive, not {seconds!r}")

    def raise_(signum, frame):
        raise TimeLimit(seconds)

    old = signal.signal(signal.SIGALRM, raise_)
    signal.setitimer(signal.ITIMER_REAL, seconds)
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, old)


DEFAULT_TIMEOUT = 600  # seconds per cell
#: Environment variable naming the chapter id when one source makes several chapters (model reviews).
CHAPTER_ID_ENV = "ROTORSTAB_CHAPTER_ID"
#: Environment variable naming the model or set file a review or set chapter reviews.
CHAPTER_MODEL_ENV = "ROTORSTAB_MODEL"


@contextlib.contextmanager
def scoped_environ(values: dict):
    """Within the block, the environment variables of ``values`` are set (a value) or removed (``None``); each is
    restored afterwards to what it was (removed again when it was not set), however the block ends.

    Parameters
    ----------
    values : dict of str to str or None
        The variables and their values for the block.

    Yields
    ------
    None
        Control to the block.
    """
    old = {k: os.environ.get(k) for k in values}
    try:
        for k, v in values.items():
            if v is None:
                os.environ.pop(k, None)
            else:
                os.environ[k] = str(v)
        yield
    finally:
        for k, v in old.items():
            if v is None:
                os.environ.pop(k, None)
            else:
                os.environ[k] = v


def chapter_env(model, chapter: str | None = None):
    """The environment of a review or set chapter for the block (:func:`scoped_environ`): the file it reviews
    (``$ROTORSTAB_MODEL``) and its chapter id (``$ROTORSTAB_CHAPTER_ID``; ``None`` removes it: the id then comes
    from the notebook's name); both restored afterwards.

    Parameters
    ----------
    model : str or Path
        The model or set file.
    chapter : str, optional
        The chapter id.

    Returns
    -------
    contextlib.AbstractContextManager
        The context manager.
    """
    return scoped_environ({CHAPTER_MODEL_ENV: str(model), CHAPTER_ID_ENV: chapter})


def chapter_id(source: Path) -> str:
    """Chapter id from its file name: ``07_r50_hover.py`` -> ``r50_hover``.

    Parameters
    ----------
    source : Path
        The chapter file (or a stem such as ``07_r50_hover``).

    Returns
    -------
    str
        The stem without its number prefix (the stem itself when it has none).
    """
    stem = Path(source).stem
    head, _, rest = stem.partition("_")
    return rest if head.isdigit() and rest else stem


# Appended to every chapter at execution: records the analysis modules the chapter imported (its real code
# dependencies) in the dependency list, beside the data files recorded by analysis.io.
_RECORD_MODULES = """
import sys as _sys, pathlib as _pl, analysis as _an
_root = _pl.Path(_an.__file__).resolve().parent
with open({deps!r}, "a") as _fh:
    for _m in list(_sys.modules.values()):
        _f = getattr(_m, "__file__", None)
        if _f and _pl.Path(_f).resolve().is_relative_to(_root):
            _fh.write(str(_pl.Path(_f).resolve()) + "\\n")
"""


#: Seconds the executor waits, after an interrupt, for the execution thread to see its killed kernel.
STOP_WAIT = 10.0


@contextlib.contextmanager
def handle_interrupts():
    """Within the block, SIGINT and SIGTERM raise :class:`Interrupted` in the main thread (the previous handlers
    are restored after it).

    Yields
    ------
    None
        Control to the block.
    """
    def raise_(signum, frame):
        raise Interrupted(signum)

    old = {sig: signal.signal(sig, raise_) for sig in (signal.SIGINT, signal.SIGTERM)}
    try:
        yield
    finally:
        for sig, h in old.items():
            signal.signal(sig, h)


def _kill(km) -> None:
    """Stop the kernel for certain: SIGKILL to its process (callable from any thread), then the manager's own
    clean-up of its connection files."""
    proc = getattr(getattr(km, "provisioner", None), "process", None)
    if proc is not None and proc.poll() is None:
        proc.kill()
        try:
            proc.wait(timeout=STOP_WAIT)
        except Exception:
            pass
    try:
        km.cleanup_resources()
    except Exception:
        pass


class _Relay:
    """The chapter's progress lines (:class:`analysis.review.progress.Steps`, appended by the kernel to
    ``path``), copied to this process's stderr as they come, each with ``[label]`` in front: the kernel's own
    stdout and stderr are the notebook's, so the progress reaches the build's terminal and never the notebook."""

    def __init__(self, path: Path, label: str):
        self.path, self.label, self.offset, self.rest = path, label, 0, b""

    def pump(self) -> None:
        """Copy the complete lines written since the last call."""
        try:
            with open(self.path, "rb") as fh:
                fh.seek(self.offset)
                data = fh.read()
        except OSError:
            return
        if not data:
            return
        self.offset += len(data)
        *lines, self.rest = (self.rest + data).split(b"\n")
        for line in lines:
            print(f"[{self.label}] {line.decode('utf-8', 'replace')}", file=sys.stderr, flush=True)


def _execute(nb, km_args: dict, sockets: str, timeout: int, source: Path, deps_file: Path, failed: Path,
             label: str = "") -> None:
    """Run the notebook in a fresh kernel (its IPC sockets in ``sockets``); the kernel is stopped however this
    ends (success, a cell error, an interrupt). The chapter's progress lines (``$ROTORSTAB_PROGRESS``, a file in
    ``sockets``) are copied to stderr with ``[label]`` in front while it runs (:class:`_Relay`).

    nbclient runs in a thread of its own while the main thread waits for it: nbclient waits for the kernel in a
    blocking zmq poll, and installs asyncio signal handlers that can only run when that poll returns (a SIGTERM
    then left the executor running until SIGKILL). In a thread other than the main one nbclient installs none,
    and the main thread stays free to take SIGINT and SIGTERM: it kills the kernel, waits up to
    :data:`STOP_WAIT` seconds for the thread to notice, and raises :class:`Interrupted`.
    """
    import threading

    import nbformat
    from jupyter_client.manager import KernelManager
    from nbclient import NotebookClient
    from nbclient.exceptions import CellExecutionError, CellTimeoutError, DeadKernelError

    # local IPC sockets instead of TCP: no open ports, no warning about unencrypted TCP
    km = KernelManager(ip=str(Path(sockets) / "k"), **km_args)
    client = NotebookClient(nb, km=km, timeout=timeout, allow_errors=False,
                            resources={"metadata": {"path": str(source.parent.parent)}})
    nb.cells.append(nbformat.v4.new_code_cell(_RECORD_MODULES.format(deps=str(deps_file)), id="record-deps"))
    box: dict = {}

    def run():
        try:
            client.execute()
        except BaseException as exc:  # handed to the main thread
            box["exc"] = exc
        finally:
            if km.has_kernel:
                try:
                    km.shutdown_kernel(now=True)
                except Exception:
                    _kill(km)

    worker = threading.Thread(target=run, name="nbclient", daemon=True)
    relay = _Relay(Path(sockets) / "progress.txt", label)
    relay.path.touch()
    try:
        # (the kernel inherits the environment when the worker starts it)
        with scoped_environ({PROGRESS_ENV: str(relay.path)}):
            worker.start()
            while worker.is_alive():
                worker.join(0.1)
                relay.pump()
    except Interrupted:
        with _deferred_signals():
            _kill(km)
            worker.join(STOP_WAIT)
        raise
    relay.pump()
    exc = box.get("exc")
    if isinstance(exc, (CellExecutionError, CellTimeoutError, DeadKernelError)):
        nbformat.write(nb, str(failed))
        if getattr(exc, "ename", "") == "DataError":  # bad input: its message names file and field; no traceback
            raise RuntimeError(f"{source.name}: {exc.evalue} (partly executed notebook kept in {failed})") from None
        plain = re.sub(r"\x1b\[[0-9;]*m", "", str(exc))  # the kernel's traceback comes with terminal colours
        raise RuntimeError(f"{source.name}: cell error; partly executed notebook kept in {failed}\n{plain}") \
            from None
    if exc is not None:
        raise exc
    nb.cells.pop()  # the module-recording cell is the build's, not the chapter's


@contextlib.contextmanager
def _deferred_signals():
    """SIGINT and SIGTERM arriving within the block are ignored (the run is being stopped already)."""
    old = {sig: signal.signal(sig, signal.SIG_IGN) for sig in (signal.SIGINT, signal.SIGTERM)}
    try:
        yield
    finally:
        for sig, h in old.items():
            signal.signal(sig, h)


def execute_chapter(source: Path, out: Path, timeout: int = DEFAULT_TIMEOUT) -> dict:
    """Execute ``source`` into ``out``; return the counts of check verdicts.

    Writes beside ``out`` the chapter's checks (``<stem>.checks.json``), its dependency list (``<stem>.deps``) and
    make fragment (``<stem>.d``); a chapter that fails leaves ``<stem>.failed.ipynb``.

    Parameters
    ----------
    source : Path
        The chapter (jupytext percent format).
    out : Path
        The executed notebook (``.ipynb``) to write.
    timeout : int
        Seconds allowed per cell.

    Returns
    -------
    dict of str to int
        Checks per verdict (``pass``, ``erratum``, ``fail``).

    Raises
    ------
    RuntimeError
        On a cell error or a missing checks file; the failed notebook is kept.
    Interrupted
        On SIGINT or SIGTERM: the kernel is stopped and the run's temporary files are removed first.
    """
    import tempfile

    import jupytext
    import nbformat

    source, out = Path(source).resolve(), Path(out).resolve()
    out.parent.mkdir(parents=True, exist_ok=True)
    stem = out.name.removesuffix(".ipynb")
    checks_file = out.with_name(stem + ".checks.json")
    deps_file = out.with_name(stem + ".deps")
    failed = out.with_name(stem + ".failed.ipynb")
    # an earlier run's output goes first: a run that fails or is interrupted leaves no notebook to be read as new
    for p in (checks_file, deps_file, failed, out, out.with_name(stem + ".d")):
        p.unlink(missing_ok=True)

    nb = jupytext.read(source)
    nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3", "language": "python"}
    # the chapter id: given by the build (one source, many chapters: model reviews), else from the output name
    cid = os.environ.get(CHAPTER_ID_ENV) or chapter_id(Path(stem))
    safe = re.sub(r"[^A-Za-z0-9_-]", "-", cid)[:48]
    for k, cell in enumerate(nb.cells):  # deterministic cell ids (nbformat draws random ones), unique in the report
        cell["id"] = f"{safe}-{k}"
    nb.metadata["chapter"] = {"id": cid, "source": source.name}
    os.environ[CHECKS_OUT_ENV] = str(checks_file)
    os.environ[DEPS_OUT_ENV] = str(deps_file)
    os.environ.setdefault("MPLBACKEND", "module://matplotlib_inline.backend_inline")
    try:
        with handle_interrupts(), tempfile.TemporaryDirectory(prefix="kernel-") as sockets:
            _execute(nb, km_args=dict(kernel_name="python3", transport="ipc"), sockets=sockets, timeout=timeout,
                     source=source, deps_file=deps_file, failed=failed, label=cid)
    except Interrupted:
        for p in (checks_file, deps_file):  # a partial run leaves nothing behind
            p.unlink(missing_ok=True)
        raise
    except RuntimeError:
        for p in (checks_file, deps_file):  # only the failed notebook is kept, for inspection
            p.unlink(missing_ok=True)
        raise
    if not checks_file.exists():
        nbformat.write(nb, str(failed))
        raise RuntimeError(f"{source.name}: no checks were saved (the last cell must call log.save()); "
                           f"notebook kept in {failed}")
    data = load_checks(checks_file)
    deps = sorted(set(deps_file.read_text().split())) if deps_file.exists() else []
    # the input manifest: what the chapter read, each file's SHA-256, beside its checks (the report's appendix)
    raw = json.loads(checks_file.read_text())
    raw["inputs"] = chapter_inputs(source, deps, os.environ.get(CHAPTER_MODEL_ENV))
    checks_file.write_text(json.dumps(raw, indent=1, allow_nan=False))
    tmp = out.with_suffix(".tmp")
    nbformat.write(nb, str(tmp))
    tmp.replace(out)
    # make fragment: the executed chapter depends on every data file it read and every module it imported
    rel = [os.path.relpath(d) for d in deps]
    out.with_name(stem + ".d").write_text(f"{os.path.relpath(out)}: {' '.join(rel)}\n" +
                                         "".join(f"{r}:\n" for r in rel))
    return {v: sum(c["verdict"] == v for c in data["checks"]) for v in VERDICTS}


def main(argv=None) -> int:
    """``python -m analysis execute SOURCE OUT [--timeout S]``: execute one chapter, print its counts.

    Parameters
    ----------
    argv : sequence of str, optional
        The command line (default ``sys.argv[1:]``).

    Returns
    -------
    int
        0 on success, 1 on a cell error or missing checks, 128 + the signal number when interrupted.
    """
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("source", type=Path)
    ap.add_argument("out", type=Path)
    ap.add_argument("--timeout", type=int, default=DEFAULT_TIMEOUT, help="seconds per cell")
    args = ap.parse_args(argv)
    t0 = time.perf_counter()
    name = os.environ.get(CHAPTER_ID_ENV) or chapter_id(Path(args.out.name.removesuffix(".ipynb")))
    try:
        counts = execute_chapter(args.source, args.out, args.timeout)
    except RuntimeError as exc:
        print(f"[{name}] ERROR after {time.perf_counter() - t0:.1f} s: {exc}", file=sys.stderr)
        return 1
    except Interrupted as exc:
        if isinstance(exc, TimeLimit):  # the caller's limit (make review's): the caller says it
            raise
        print(f"[{name}] interrupted by {exc} after {time.perf_counter() - t0:.1f} s: kernel stopped, nothing "
              "written", file=sys.stderr, flush=True)
        return 128 + exc.signum
    total = sum(counts.values())
    print(f"[{name}] executed in {time.perf_counter() - t0:.1f} s: {total} checks, "
          f"{counts['pass']} pass, {counts['query']} query, {counts['erratum']} erratum, {counts['fail']} fail",
          flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
