"""The 1-minute load the benchmarks print beside their figures: a figure measured above 0.3
is flagged as measured on a busy machine."""

from __future__ import annotations

import os

BUSY = 0.3


def load() -> str:
    one = os.getloadavg()[0]
    return f"load {one:.2f}" + (f" (busy: above {BUSY})" if one > BUSY else "")
