"""``python -m analysis <command>``: the project's command line (:mod:`analysis.cli`)."""

from analysis.cli import main

raise SystemExit(main())
