"""Build tooling: execute chapters, assemble the report, judge and compare results (not used by chapters)."""
