"""Best-of-several wall time of a call, shared by the benchmark scripts."""

import time

__all__ = ["best"]


def best(fn, repeat=5, number=1):
    """Smallest mean time per call [s] over ``repeat`` rounds of ``number`` calls, and the last result."""
    times = []
    for _ in range(repeat):
        t = time.perf_counter()
        for _ in range(number):
            out = fn()
        times.append((time.perf_counter() - t) / number)
    return min(times), out
