"""Where the package finds its own files: the report's templates and the review chapters' sources, in a checkout and a wheel.

The templates live in the project's top-level ``templates/`` folder and the review chapters in ``chapters/``; the
package reaches them as ``analysis/templates`` and ``analysis/sources/{model,set}_review.py`` (links in a
checkout, copies in a wheel: ``pyproject.toml``'s ``package-data``), through :mod:`importlib.resources`, so an
installed ``rotorstab`` renders the HTML and PDF of a review outside a checkout. A zipped install is not supported
(WeasyPrint, jinja2 and jupytext read the files from disk).
"""

from __future__ import annotations

from importlib.resources import files
from pathlib import Path

__all__ = ["TEMPLATES", "PACKAGE_DIR", "TEMPLATE_FILES", "REVIEW_CHAPTER", "SET_CHAPTER"]

#: The installed package's folder (a checkout's ``analysis/``, or ``site-packages/analysis``).
PACKAGE_DIR = Path(str(files("analysis")))
#: The report's templates: ``report.html.j2`` (jinja2), ``report.css`` (HTML and PDF), ``reviewer.css`` and
#: ``report.js`` (the reviewer's page, inlined).
TEMPLATES = PACKAGE_DIR / "templates"
#: The files the pipeline reads from :data:`TEMPLATES`.
TEMPLATE_FILES = ("report.html.j2", "report.css", "reviewer.css", "report.js")
#: The source of every model file's review chapter (``chapters/model_review.py``), as the package ships it.
REVIEW_CHAPTER = PACKAGE_DIR / "sources" / "model_review.py"
#: The source of every set file's review chapter (``chapters/set_review.py``), as the package ships it.
SET_CHAPTER = PACKAGE_DIR / "sources" / "set_review.py"
