"""The model files of a folder whose names the build can use, for the Makefile (stdlib only: it runs while make
reads the Makefile, before the virtual environment need exist).

Usage::

    python analysis/pipeline/modelnames.py models          # model files
    python analysis/pipeline/modelnames.py --sets models   # set files

Prints the ``*.toml`` and ``*.mat`` files of the folder (``*.set.toml`` with ``--sets``, never without), sorted,
one a line. A file whose name is outside
``[A-Za-z0-9_.+-]`` (or starts with ``-``) is named on stderr and left out: its name would reach make and the
shell (``$``, quotes, ``;``, spaces), the chapter id and the file names of the build. The rule is
:data:`analysis.io.FILE_NAME_RULE`; ``tests/test_make_names.py`` keeps the two the same.
"""

from __future__ import annotations

import argparse
import re
import sys
from pathlib import Path

__all__ = ["NAME", "split", "main"]

#: Allowed model file names (the same rule as analysis.io.check_file_name).
NAME = re.compile(r"[A-Za-z0-9_.+][A-Za-z0-9_.+-]*")


def split(folder: str | Path, sets: bool = False) -> tuple[list[str], list[str]]:
    """The usable model files of ``folder`` and the refused ones (paths as strings, sorted); with ``sets`` the set
    files (``*.set.toml``) instead, which are never model files.

    Parameters
    ----------
    folder : str or Path
        The folder (a missing folder has no files).
    sets : bool
        List set files instead of model files.

    Returns
    -------
    ok, bad : list of str
        The files whose names match :data:`NAME`, and the others (only ``.toml`` and ``.mat`` files are looked at).
    """
    folder = Path(folder)
    if not folder.is_dir():
        return [], []
    ok, bad = [], []
    for p in sorted(folder.iterdir(), key=lambda p: p.name):
        if p.suffix not in (".toml", ".mat") or not p.is_file():
            continue
        if p.name.endswith(".set.toml") != sets:
            continue
        (ok if NAME.fullmatch(p.name) and p.name not in (".toml", ".mat") else bad).append(str(p))
    return ok, bad


def main(argv=None) -> int:
    """``names [--sets] [FOLDER]``: print the model (or set) files of FOLDER whose names the build accepts; name
    the others on stderr.

    Parameters
    ----------
    argv : sequence of str, optional
        The command line (default ``sys.argv[1:]``).

    Returns
    -------
    int
        0.
    """
    ap = argparse.ArgumentParser(description="list the model (or --sets: set) files of a folder whose names are "
                                 "safe for the build")
    ap.add_argument("folder", nargs="?", default="models", help="default: %(default)s")
    ap.add_argument("--sets", action="store_true", help="list *.set.toml files instead of model files")
    args = ap.parse_args(list(sys.argv[1:] if argv is None else argv))
    ok, bad = split(args.folder, sets=args.sets)
    for b in bad:
        chars = sorted({c for c in Path(b).name if not re.fullmatch(r"[A-Za-z0-9_.+-]", c)})
        print(f"[models] {b!r} skipped: file name not allowed ({', '.join(repr(c) for c in chars) or 'leading -'}); "
              "a model file's name must be letters, digits and _ . + - only", file=sys.stderr)
    print("\n".join(ok))
    return 0


if __name__ == "__main__":
    sys.exit(main())
