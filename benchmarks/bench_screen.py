"""Wall time of screening: the quick plan with 1 and 2 workers (the speed-up), and with
``--full`` every stage of the thesis's plan (about 40 minutes on 2 cores).

Each run starts from an empty store in a temporary folder, so nothing is reused.

    python benchmarks/bench_screen.py [--full] [--workers 2]
"""

from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path

from ashev.screening import load_plan, screen
from ashev.store import Store


def timed(plan_name: str, workers: int, folder: Path):
    store = Store(folder / f"{plan_name}_{workers}.db")
    start = time.perf_counter()
    result = screen(load_plan(plan_name), store, workers=workers)
    wall = time.perf_counter() - start
    store.close()
    return wall, result


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--full", action="store_true")
    parser.add_argument("--workers", type=int, default=2)
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        one, result = timed("quick", 1, folder)
        two, _ = timed("quick", 2, folder)
        print(f"quick plan: evaluations={result.evaluated} wall_1_worker_s={one:.1f} wall_2_workers_s={two:.1f} "
              f"speedup={one / two:.2f}")
        if args.full:
            wall, result = timed("thesis", args.workers, folder)
            for stage, counts in result.stages.items():
                print(f"thesis plan stage {stage}: {counts['entered']} -> {counts['passed']} "
                      f"wall_s={result.wall_s[stage]:.0f}")
            print(f"thesis plan: workers={args.workers} evaluations={result.evaluated} wall_s={wall:.0f}")


if __name__ == "__main__":
    main()
