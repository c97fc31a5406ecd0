"""Progress of a run over many members: a bar on a terminal (rich), one plain line per N members elsewhere.

Both say the same: members done of the total, the rate [members/s], the time left, and the members with a failed
check, refused (bad input) and not reviewed (time limit, a worker that died) so far; the bar fits 80 columns
(``━━━━━━━━╸━━━ 25/500 3.1/s 2 min 33 s left: 2 failed, 0 refused, 0 not reviewed``). The line reads
``[review] 25/500 members, 3.1 members/s, 2 min 33 s left: 2 with failed checks, 0 refused, 0 not reviewed``, in
the ``[name] ...`` form of the report's own progress lines (``make report``, ``make review``). Both go to stderr:
stdout keeps the summary (or ``--json``).

Inside a chapter (check power, a set's members: :class:`Steps`, :func:`steps`) the work runs in a Jupyter kernel,
whose stdout and stderr, file descriptors included, become the notebook's outputs. Its progress lines go instead
to the file named by ``$ROTORSTAB_PROGRESS`` (:data:`PROGRESS_ENV`), which the chapter's executor
(:mod:`analysis.pipeline.execute`) creates and copies, line by line as they come, to the build's stderr with the
chapter's name in front: ``[review_x] check power: 1200/5460 planted errors, 41.3/s, 1 min 42 s left``. At most one
line every :data:`PROGRESS_SECONDS` seconds (``$ROTORSTAB_PROGRESS_SECONDS`` for one run), the first only once the
work has taken that long, and a last one when it ends; nothing when the variable is unset (a chapter run by
hand, the tests), unless the caller names where the lines go (:func:`progress_to`: ``rotorstab review FILE
--power`` prints ``[review] big.toml: check power: ...`` on stderr).
"""

from __future__ import annotations

import contextlib
import os
import sys
import time
from typing import Callable, Iterable, Iterator

from rich.console import Console
from rich.progress import BarColumn, MofNCompleteColumn, TextColumn
from rich.progress import Progress as _Bar

__all__ = ["PROGRESS_ENV", "PROGRESS_SECONDS", "PROGRESS_SECONDS_ENV", "Progress", "Steps", "duration",
           "progress_to", "steps"]

#: Environment variable naming the file a chapter's progress lines are appended to (set by the executor).
PROGRESS_ENV = "ROTORSTAB_PROGRESS"
#: Seconds between two progress lines of a chapter's long work (:class:`Steps`).
PROGRESS_SECONDS = 5.0
#: Environment variable overriding :data:`PROGRESS_SECONDS` for one run (``0``: a line per step).
PROGRESS_SECONDS_ENV = "ROTORSTAB_PROGRESS_SECONDS"


def duration(s: float | None) -> str:
    """A duration for a person: ``45 s``, ``2 min 33 s``, ``3 h 05 min``.

    Parameters
    ----------
    s : float or None
        The duration [s] (None: not known yet).

    Returns
    -------
    str
        The text (``?`` when not known).
    """
    if s is None:
        return "?"
    s = max(0, int(round(s)))
    if s < 60:
        return f"{s} s"
    if s < 3600:
        return f"{s // 60} min {s % 60:02d} s"
    return f"{s // 3600} h {s % 3600 // 60:02d} min"


class Progress:
    """Progress of a run, told each finished member (:meth:`advance`); a context manager around the run.

    Parameters
    ----------
    total : int
        Members in the run (each model file, each set member, each set).
    every : int
        Off a terminal: one line per this many members, and one at the end.
    stream : file, optional
        Where it goes (default ``sys.stderr``); a bar when it is a terminal.
    """

    def __init__(self, total: int, every: int = 25, stream=None):
        self.total, self.every = total, max(1, int(every))
        self.stream = sys.stderr if stream is None else stream
        self.done = self.fresh = 0
        self.failed = self.refused = self.not_reviewed = 0
        self._t0 = None
        self._bar = self._task = None
        try:
            self.tty = bool(self.stream.isatty())
        except (AttributeError, ValueError):
            self.tty = False

    def __enter__(self):
        self._t0 = time.monotonic()
        if self.tty:
            self._bar = _Bar(BarColumn(bar_width=12), MofNCompleteColumn(), TextColumn("{task.fields[rate]}"),
                             TextColumn("{task.fields[left]} left:"), TextColumn("{task.fields[short]}"),
                             console=Console(file=self.stream), transient=False)
            self._bar.start()
            self._task = self._bar.add_task("review", total=self.total, completed=self.done, rate="", left="?",
                                            short=self._findings(short=True))
        return self

    def __exit__(self, *exc) -> None:
        if self._bar is not None:
            self._bar.stop()
            self._bar = None
        elif self.fresh and self.done % self.every:  # (the end's line, unless the last step printed it)
            self._line()

    def rate(self) -> float | None:
        """Members reviewed per second in this run (those taken from a results file not counted).

        Returns
        -------
        float or None
            [members/s]; None before the first.
        """
        if not self.fresh or self._t0 is None:
            return None
        return self.fresh / max(time.monotonic() - self._t0, 1e-9)

    def left(self) -> float | None:
        """The time left at the rate so far [s].

        Returns
        -------
        float or None
            [s]; None before the first member.
        """
        r = self.rate()
        return None if not r else (self.total - self.done) / r

    def _findings(self, short: bool = False) -> str:
        return (f"{self.failed} {'failed' if short else 'with failed checks'}, {self.refused} refused, "
                f"{self.not_reviewed} not reviewed")

    def line(self) -> str:
        """The progress as one line of text.

        Returns
        -------
        str
            ``[review] done/total members, rate, time left: findings``.
        """
        r = self.rate()
        return (f"[review] {self.done}/{self.total} members, " + (f"{r:.3g} members/s, " if r else "")
                + f"{duration(self.left()) if self.done < self.total else 'none'} left: {self._findings()}")

    def _line(self) -> None:
        print(self.line(), file=self.stream, flush=True)

    def advance(self, record: dict, fresh: bool = True) -> None:
        """One member finished.

        Parameters
        ----------
        record : dict
            Its record (``status``, ``failed``: :func:`analysis.review.batch.review_member`).
        fresh : bool
            Reviewed in this run (False: taken from the results file by ``--resume``, not counted in the rate).
        """
        self.done += 1
        self.fresh += bool(fresh)
        st = record.get("status")
        if st == "refused":
            self.refused += 1
        elif st == "not reviewed":
            self.not_reviewed += 1
        elif record.get("failed"):
            self.failed += 1
        if self._bar is not None:
            r = self.rate()
            self._bar.update(self._task, completed=self.done, short=self._findings(short=True),
                             rate=f"{r:.3g}/s" if r else "", left=duration(self.left()))
        elif fresh and self._t0 is not None and self.done % self.every == 0:
            self._line()


_SINK: list = []  # where the lines go when $ROTORSTAB_PROGRESS is unset (progress_to), innermost last


@contextlib.contextmanager
def progress_to(write: Callable[[str], None]):
    """Within the block, the lines of :class:`Steps` go to ``write`` (unless ``$ROTORSTAB_PROGRESS`` names a
    file: a chapter's executor listens there).

    Parameters
    ----------
    write : callable
        Takes each line (without a line end).

    Yields
    ------
    None
        Control to the block.
    """
    _SINK.append(write)
    try:
        yield
    finally:
        _SINK.pop()


def _progress_file() -> Callable[[str], None] | None:
    """Append a line to ``$ROTORSTAB_PROGRESS`` (else :func:`progress_to`'s, else None: no progress)."""
    path = os.environ.get(PROGRESS_ENV)
    if not path:
        return _SINK[-1] if _SINK else None

    def write(line: str) -> None:
        try:
            with open(path, "a", encoding="utf-8") as fh:
                fh.write(line + "\n")
        except OSError:  # progress is never worth a failed chapter
            pass
    return write


def _interval() -> float:
    try:
        v = float(os.environ.get(PROGRESS_SECONDS_ENV, PROGRESS_SECONDS))
    except ValueError:
        return PROGRESS_SECONDS
    return v if v >= 0 else PROGRESS_SECONDS


class Steps:
    """Progress of one long piece of work in a chapter (a context manager, told each step by :meth:`advance`):
    ``check power: 1200/5460 planted errors, 41.3/s, 1 min 42 s left``, at most one line every ``every`` seconds,
    the first once the work has taken that long, and ``check power: 5460/5460 planted errors in 2 min 12 s,
    41.4/s`` at the end when a line was written. The lines go to ``write`` (default: the file of
    ``$ROTORSTAB_PROGRESS``, never the notebook; none when it is unset).

    Parameters
    ----------
    what : str
        The work (``check power``).
    total : int
        Its steps.
    unit : str
        What a step is (``planted errors``).
    every : float, optional
        Seconds between two lines (default ``$ROTORSTAB_PROGRESS_SECONDS``, else :data:`PROGRESS_SECONDS`).
    write : callable, optional
        Takes each line (default: the progress file).
    clock : callable
        The time [s] (``time.monotonic``).
    """

    def __init__(self, what: str, total: int, unit: str, every: float | None = None,
                 write: Callable[[str], None] | None = None, clock: Callable[[], float] = time.monotonic):
        self.what, self.total, self.unit = what, int(total), unit
        self.every = _interval() if every is None else float(every)
        self.write = _progress_file() if write is None else write
        self.clock = clock
        self.done = 0
        self.lines = 0
        self._t0 = self._last = None

    def __enter__(self):
        self._t0 = self._last = self.clock()
        return self

    def __exit__(self, exc_type, *exc) -> None:
        if exc_type is None and self.lines and self.write is not None:
            self.write(self.line(final=True))
            self.lines += 1

    def line(self, final: bool = False) -> str:
        """The progress as one line (without the chapter's name, which the executor puts in front).

        Parameters
        ----------
        final : bool
            The line at the end: the time taken instead of the time left.

        Returns
        -------
        str
            ``what: done/total unit, rate/s, time left`` (or ``in time taken, rate/s``).
        """
        t = max(self.clock() - self._t0, 1e-9)
        rate = self.done / t
        head = f"{self.what}: {self.done}/{self.total} {self.unit}"
        if final:
            return f"{head} in {duration(t)}, {rate:.3g}/s"
        left = (self.total - self.done) / rate if rate else None
        return f"{head}, {rate:.3g}/s, {duration(left)} left"

    def advance(self, n: int = 1) -> None:
        """``n`` steps done; a line when ``every`` seconds have passed since the last (or the start).

        Parameters
        ----------
        n : int
            Steps done.
        """
        self.done += n
        if self.write is None or self._t0 is None:
            return
        now = self.clock()
        if now - self._last >= self.every and self.done < self.total:
            self._last = now
            self.write(self.line())
            self.lines += 1


def steps(items: Iterable, what: str, unit: str, total: int | None = None, **kw) -> Iterator:
    """Iterate over ``items``, telling :class:`Steps` of each one done (``for m in steps(members, "members",
    "members"): ...``).

    Parameters
    ----------
    items : iterable
        The work, one item a step.
    what, unit : str
        As :class:`Steps`.
    total : int, optional
        The steps (default ``len(items)``).
    **kw : dict
        Passed to :class:`Steps`.

    Yields
    ------
    object
        Each item, in turn.
    """
    with Steps(what, len(items) if total is None else total, unit, **kw) as st:
        for item in items:
            yield item
            st.advance()
