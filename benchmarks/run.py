"""Run every benchmark script in this folder and report its wall time and peak Python memory (not a test)."""

import runpy
import sys
import time
import tracemalloc
from pathlib import Path

here = Path(__file__).resolve().parent
for script in sorted(here.glob("bench_*.py")):
    print(f"== {script.name}", flush=True)
    sys.argv = [str(script)]
    tracemalloc.start()
    t0 = time.perf_counter()
    runpy.run_path(str(script), run_name="__main__")
    _, peak = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    print(f"-- {script.name}: {time.perf_counter() - t0:.2f} s in all (under tracemalloc), "
          f"peak traced memory {peak / 2**20:.1f} MiB", flush=True)
