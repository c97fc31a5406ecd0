"""Run every benchmark script in this folder, each in its own process, and report its wall time and peak memory.

Timings inside the scripts are best-of-several wall times; memory is the process's peak resident set size
(``ru_maxrss`` from ``wait4``), which includes the interpreter and the libraries the script imports.
Nothing here is a test: no number is asserted.
"""

import os
import subprocess
import sys
import time
from pathlib import Path

here = Path(__file__).resolve().parent
for script in sorted(here.glob("bench_*.py")):
    print(f"== {script.name}", flush=True)
    t0 = time.perf_counter()
    proc = subprocess.Popen([sys.executable, str(script)])
    _, status, usage = os.wait4(proc.pid, 0)
    proc.returncode = os.waitstatus_to_exitcode(status)
    print(f"-- {script.name}: {time.perf_counter() - t0:.2f} s in all, peak RSS {usage.ru_maxrss / 1024:.0f} MiB"
          f"{'' if proc.returncode == 0 else f', EXIT STATUS {proc.returncode}'}", flush=True)
    if proc.returncode:
        sys.exit(proc.returncode)
