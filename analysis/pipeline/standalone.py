"""Standalone review of one model file: ``make review MODEL=...`` (no shell ever sees the file name).

Usage::

    python -m analysis.pipeline.standalone [FILE] [--out-root build/review] [--timeout 600]

The model file is the argument, or the environment variable ``ROTORSTAB_REVIEW_MODEL`` (what ``make review``
passes: make exports ``MODEL`` unexpanded, so ``$(shell ...)``, ``$HOME``, quotes and ``;`` in a file name are
just characters). Steps:

1. the file name must follow :data:`analysis.io.FILE_NAME_RULE` (else exit 2, naming the characters
   allowed);
2. the output name (the stem, :func:`analysis.io.files.output_name`) must not be empty, ``.``, ``..``, hidden
   or over-long, its folders must lie directly inside ``<out-root>``, and the file must be a regular file within
   its size bound (else exit 2, and nothing is removed);
3. under a lock per output name (``<out-root>/<name>.lock``: a second review of that name waits, saying so),
   and unless ``<out-root>/<name>/`` is the review of another existing file of the same name (refused, naming
   both: ``<out-root>/<name>.source`` records whose it is), the earlier review in ``<out-root>/<name>/`` is set
   aside (``.<name>.previous``) and its ``.chapters`` and ``.parts`` removed: a published review replaces it, a
   run that fails removes it too (a failed run never leaves old verdicts to be read as new ones), and a run whose
   files cannot be written (no space, read-only) puts it back and says so;
4. the file is read (``analysis.io.load_model``): a ``DataError`` is printed as one line, exit 2, no
   traceback;
5. the review chapter is executed, assembled (HTML, PDF, ``results.json``, published together) and its verdict
   printed: exit 0, or 1 when a check fails or the chapter raised; on SIGINT/SIGTERM 130/143. Steps 4 and 5 have
   a time limit (``--timeout``, :data:`REVIEW_TIMEOUT` = 600 s by default; ``make review ... TIMEOUT=S``): past
   it the kernel is stopped, nothing of the run is left (no half-written report) and one line says
   ``not reviewed: time limit (S s)``, naming the file: exit 3, as ``rotorstab review``'s members not reviewed.
"""

from __future__ import annotations

import argparse
import contextlib
import fcntl
import os
import shutil
import sys
import time
from pathlib import Path

from analysis.io import FILE_NAME_RULE, DataError, check_file_name, load_model
from analysis.io.files import output_dir, output_name, regular_file
from analysis.pipeline import assemble, execute, verdict
from analysis.requirements import CRITERIA_ENV
from analysis.requirements.format import shipped_criteria
from analysis.review.batch import NOT_REVIEWED
from analysis.review.sets import load_set
from analysis.base.resources import REVIEW_CHAPTER, SET_CHAPTER

__all__ = ["MODEL_ENV", "REVIEW_TIMEOUT", "main"]

#: Environment variable carrying the model file from make (never pasted into a recipe).
MODEL_ENV = "ROTORSTAB_REVIEW_MODEL"
#: The default time limit of a review [s] (``make review ... TIMEOUT=S``, ``--timeout S``): reading the file,
#: executing its chapter and assembling the report; past it the review is "not reviewed: time limit", exit 3.
REVIEW_TIMEOUT = 600
#: Seconds the chapter's per-cell bound under ``make review`` lies beyond the review's time limit (never reached:
#: the limit comes first).
CELL_SLACK = 60


def main(argv=None) -> int:
    """Review one model file or set file (see the module docstring).

    Parameters
    ----------
    argv : sequence of str, optional
        The command line (default ``sys.argv[1:]``): the model or set file (default ``$ROTORSTAB_REVIEW_MODEL``),
        ``--out-root`` and ``--timeout``.

    Returns
    -------
    int
        0 all checks hold; 1 a check fails or the chapter raised; 2 a refused file name, a missing file, a
        DataError, an output folder that holds the review of another file of the same name, or a failed write
        (no space, read-only: one line naming the path and the cause); 3 not reviewed: the time limit passed;
        130/143 interrupted by SIGINT/SIGTERM.
    """
    ap = argparse.ArgumentParser(prog="make review", description=__doc__.splitlines()[0])
    ap.add_argument("model", nargs="?", default=None, help=f"model file (default: ${MODEL_ENV})")
    ap.add_argument("--out-root", type=Path, default=Path("build/review"))
    ap.add_argument("--timeout", type=int, default=REVIEW_TIMEOUT,
                    help=f"the review's time limit [s] (default {REVIEW_TIMEOUT}): reading, the chapter, the report")
    args = ap.parse_args(argv)
    model = args.model if args.model is not None else os.environ.get(MODEL_ENV, "")
    if args.timeout <= 0:
        print(f"make review: the time limit must be a positive number of seconds, not {args.timeout}",
              file=sys.stderr)
        return 2
    if not model:
        print("usage: make review MODEL=path/to/model.toml (or .mat)", file=sys.stderr)
        return 2

    try:
        path = check_file_name(model)
    except DataError:
        print(f"make review: file name {Path(model).name!r} not allowed: a model file's name must be "
              f"{FILE_NAME_RULE}. Rename the file (the folder may be named anything).", file=sys.stderr)
        return 2
    is_set = path.name.endswith(".set.toml")
    # nothing is removed before the name, its output folders and the file itself are known to be good: a name
    # that is refused or not found deletes nothing
    try:
        name = output_name(path)
        out, chapters, parts = (output_dir(args.out_root, name, s) for s in ("", ".chapters", ".parts"))
        regular_file(path, "set file" if is_set else "model file")
        # the criteria the review holds the model against (CRITERIA, $ROTORSTAB_CRITERIA): a folder given but
        # missing, unreadable or malformed stops the review here, not in the chapter
        shipped_criteria(os.environ.get(CRITERIA_ENV))
    except DataError as exc:
        print(f"make review: {exc}", file=sys.stderr)
        return 2
    try:
        args.out_root.mkdir(parents=True, exist_ok=True)
        with _locked(args.out_root / f"{name}.lock", name):
            refused = _same_name_elsewhere(args.out_root / f"{name}.source", path, out)
            if refused:
                print(f"make review: {refused}", file=sys.stderr)
                return 2
            return _review(path, name, is_set, out, chapters, parts, args)
    except OSError as exc:
        # a full disk, a read-only folder, a name too long: one line naming the path and the cause, no traceback
        return _unwritten(exc, path, args.out_root, out, kept=False)


def _unwritten(exc: OSError, path: Path, out_root: Path, out: Path, kept: bool) -> int:
    """One line for a review whose files could not be written or removed (naming the path and the cause, and
    whether the earlier review of that name is kept); exit status 2."""
    where = exc.filename or out_root
    earlier = (f"; the earlier complete review in {out} is kept (not this run's: the file may have changed since)"
               if kept else f"; what {out} holds is not this run's review" if os.path.lexists(out) else "")
    print(f"make review: {where}: {exc.strerror or exc} (writing or removing the review's files); the review "
          f"of {path.name} was not published{earlier}: free space there, make {out_root} writable, or build "
          "elsewhere with B=...", file=sys.stderr)
    return 2


@contextlib.contextmanager
def _locked(lock: Path, name: str):
    """Hold ``lock`` (an exclusive ``flock``) for the block: a second review of the same name waits for the first,
    saying so, instead of racing it on one folder."""
    with open(lock, "a") as fh:
        try:
            fcntl.flock(fh, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            print(f"make review: another review of {name!r} is running (lock {lock}); waiting for it",
                  file=sys.stderr)
            fcntl.flock(fh, fcntl.LOCK_EX)
        try:
            yield
        finally:
            fcntl.flock(fh, fcntl.LOCK_UN)


def _same_name_elsewhere(marker: Path, path: Path, out: Path) -> str:
    """Refuse a file whose output folder holds the review of another existing file of the same name (two models
    ``a/x.toml`` and ``b/x.toml`` would share ``build/review/x/``); record this file as the folder's otherwise.
    Returns the refusal, naming both paths, or ``""``."""
    mine = os.path.realpath(path)
    try:
        theirs = marker.read_text(encoding="utf-8").strip()
    except (FileNotFoundError, UnicodeDecodeError):
        theirs = ""
    if theirs and theirs != mine and os.path.isfile(theirs):
        return (f"{out} is the review of {theirs}; {mine} has the same output name {out.name!r}. Rename one of "
                f"them, or remove {out} (and {marker}) to review the other there")
    marker.write_text(mine + "\n", encoding="utf-8")
    return ""


def _review(path: Path, name: str, is_set: bool, out: Path, chapters: Path, parts: Path, args) -> int:
    """Steps 3 to 5 of the module docstring, under the output folder's lock."""
    # The earlier complete review of this name is set aside (renamed to .<name>.previous: no output name starts
    # with a dot), not yet removed. A run that publishes replaces it; a run whose files cannot be written (no
    # space, a read-only folder) puts it back and says so, as the report's atomic swap keeps the previous report;
    # a run that fails otherwise (the file refused, the chapter raised, the time limit, an interrupt) removes it:
    # no earlier verdict is left where it could be read as this run's. What an earlier run left half-done goes
    # first. (An earlier review that cannot be set aside, a read-only folder, is an OSError: said, not kept
    # silently.)
    previous = out.with_name(f".{name}.previous")
    for d in (previous, chapters, parts):
        if os.path.lexists(d):
            shutil.rmtree(d)
    if os.path.lexists(out):
        os.rename(out, previous)
    kind = "set" if is_set else "review"
    t0 = time.monotonic()
    try:
        # the time limit bounds the whole review: reading, the chapter (its kernel is stopped) and the assembly
        with execute.time_limit(args.timeout):
            status = _reviewed(path, name, kind, out, chapters, parts, args.timeout + CELL_SLACK)
    except execute.TimeLimit as exc:
        # nothing half-written: the run's notebook, parts and any folder it was publishing go
        for d in (out, chapters, parts, previous):
            shutil.rmtree(d, ignore_errors=True)
        print(f"make review: {path}: not reviewed: time limit ({exc.seconds:g} s) reached after "
              f"{time.monotonic() - t0:.1f} s; nothing published (a longer limit: make review ... TIMEOUT=S, "
              f"or --timeout S)", file=sys.stderr, flush=True)
        return NOT_REVIEWED
    except OSError as exc:
        kept = os.path.lexists(previous) and not os.path.lexists(out)
        if kept:
            os.rename(previous, out)
        return _unwritten(exc, path, args.out_root, out, kept=kept)
    except BaseException:
        shutil.rmtree(previous, ignore_errors=True)
        raise
    shutil.rmtree(previous, ignore_errors=True)
    # published: the verdict is read outside the time limit (the alarm cannot unpublish a complete review)
    return verdict.main([str(out / "results.json")]) if status is None else status


def _reviewed(path: Path, name: str, kind: str, out: Path, chapters: Path, parts: Path,
              cell_timeout: int) -> int | None:
    """Read the file, execute its chapter, assemble and publish it (within the time limit): None when published,
    else the exit status."""
    try:
        if kind == "set":
            load_set(path)
        else:
            load_model(path)
    except DataError as exc:
        print(f"make review: {exc}", file=sys.stderr)
        return 2

    nb = chapters / f"01_{kind}_{name}.ipynb"
    source = SET_CHAPTER if kind == "set" else REVIEW_CHAPTER
    with execute.chapter_env(path, f"{kind}_{name}"):  # (restored after: main() may be called in-process)
        # (no cell reaches its per-cell bound: the review's time limit comes first)
        status = execute.main([str(source), str(nb), "--timeout", str(cell_timeout)])
    if status:
        return status
    try:
        with execute.handle_interrupts():
            # a model file's review takes its title and subtitle from the file (analysis.present.docmeta); a set names
            # itself
            title = ["--title", f"Review of the model set {path.name}"] if kind == "set" else []
            status = assemble.main(["--out", str(out), *title, str(nb)])
    except execute.TimeLimit:
        raise
    except execute.Interrupted as exc:
        print(f"[{kind}_{name}] interrupted by {exc} while assembling: nothing published", file=sys.stderr)
        shutil.rmtree(out, ignore_errors=True)
        return 128 + exc.signum
    if status:
        shutil.rmtree(out, ignore_errors=True)
        return status
    return None


if __name__ == "__main__":
    sys.exit(main())
