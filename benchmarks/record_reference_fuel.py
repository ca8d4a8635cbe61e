"""Record every shipped topology's fuel on UDDS and HWFET, to check that tightening the input
checks changes no valid result (``tests/test_reference_fuel.py`` compares against the file).

    python benchmarks/record_reference_fuel.py [OUT]   (default tests/reference_fuel.json)

Runs each topology the installed plugins ship (the clutch plugin's included) with its own
settings and prints one line per run; the file holds status, score and fuel in grams.
"""

from __future__ import annotations

import json
import subprocess
import sys
import time
from pathlib import Path

import ashev
from ashev.plugins import default_registry
from ashev.runner import run

CYCLES = ("udds", "hwfet")


def shipped_topologies() -> list[str]:
    names = set()
    for directory in default_registry().topology_dirs:
        names.update(path.stem for path in Path(directory).glob("*.yaml"))
    return sorted(names)


def main(out: Path) -> None:
    commit = subprocess.run(["git", "rev-parse", "HEAD"], capture_output=True, text=True).stdout.strip()
    records = {}
    for name in shipped_topologies():
        for cycle in CYCLES:
            start = time.perf_counter()
            result = run(name, cycle)
            records[f"{name}/{cycle}"] = {"status": result.status, "score": result.score,
                                          "fuel_g": result.costs.get("fuel_g")}
            print(f"{name:28s} {cycle:6s} {result.status:16s} score {result.score:9.3f}  "
                  f"({time.perf_counter() - start:.1f} s)", flush=True)
    out.write_text(json.dumps({"commit": commit, "ashev": ashev.__version__, "runs": records}, indent=1) + "\n",
                   encoding="utf-8")
    print(f"wrote {out}")


if __name__ == "__main__":
    main(Path(sys.argv[1]) if len(sys.argv) > 1 else Path(__file__).resolve().parent.parent / "tests" / "reference_fuel.json")
