"""First-run time of the README's usage command: numba compiles the DP kernels on the first
run of a new installation (issue 16, item 6). Measured with an empty numba cache (a fresh
``NUMBA_CACHE_DIR``) and again with the cache it filled, each in a new process, beside the
1-minute load before each run (a figure measured above a load of 0.3 is flagged).

    python benchmarks/bench_first_run.py [--repeat N]
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
import tempfile
import time

COMMAND = ["-m", "ashev", "run", "topologies/powersplit.yaml", "--cycle", "hwfet"]  # the README's usage line


def timed(env: dict) -> float:
    start = time.perf_counter()
    subprocess.run([sys.executable, *COMMAND], env=env, check=True, stdout=subprocess.DEVNULL)
    return time.perf_counter() - start


def load() -> str:
    one = os.getloadavg()[0]
    return f"load {one:.2f}" + (" (busy: above 0.3)" if one > 0.3 else "")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=1, help="cold runs, each with its own empty cache")
    args = parser.parse_args()
    os.chdir(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
    for _ in range(args.repeat):
        with tempfile.TemporaryDirectory() as cache:
            env = {**os.environ, "NUMBA_CACHE_DIR": cache}
            before = load()  # the load before the run: the run itself raises it
            print(f"first run (empty numba cache): {timed(env):.1f} s  [{before} before it]", flush=True)
            time.sleep(20)
            before = load()
            print(f"second run (its cache):        {timed(env):.1f} s  [{before} before it]", flush=True)


if __name__ == "__main__":
    main()
