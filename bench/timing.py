"""Timing helpers shared by the benchmarks (each script imports this from its own folder)."""

from __future__ import annotations

import statistics
import time
from typing import Callable


def time_calls(fn: Callable[[], object], repeats: int) -> list[float]:
    """Seconds taken by each of repeats calls of fn()."""
    samples = []
    for _ in range(repeats):
        start = time.perf_counter()
        fn()
        samples.append(time.perf_counter() - start)
    return samples


def median_seconds(fn: Callable[[], object], repeats: int) -> float:
    """Median seconds per call of fn() over repeats calls."""
    return statistics.median(time_calls(fn, repeats))
