"""Evolutionary search against enumeration on the thesis's space.

Every genome of the space is scored once (the exhaustive optimum); then the evolutionary
search runs with a budget of a quarter of those evaluations for five seeds, and the script
prints how many found the exhaustive optimum and how many evaluations each needed.

The objective is one screening stage at the catalogue sizes: the launch of HWFET
(``hwfet_start``), 101 SOC points, 9 x 9 engine torque and speed.

    python benchmarks/bench_search.py
"""

from __future__ import annotations

import time

from ashev.genome import enumerate_genomes, load_space
from ashev.search import evolve, genome_evaluator

CYCLE = "hwfet_start"
GRID = {"bat.soc": 101}
CONTROLS = {"ice.shaft.torque": 9, "ice.shaft.speed": 9}


def main() -> None:
    space = load_space("thesis")
    evaluate = genome_evaluator(space, CYCLE, grid=GRID, controls=CONTROLS)
    start = time.perf_counter()
    scores = {g: evaluate(g) for g in enumerate_genomes(space)}
    optimum = min(scores, key=lambda g: (scores[g], g))
    print(f"exhaustive: {len(scores)} genomes in {time.perf_counter() - start:.0f} s; "
          f"optimum {optimum} score {scores[optimum]:.3f}")
    budget = len(scores) // 4
    hits = 0
    for seed in range(5):
        cached = scores.__getitem__  # the same scores, without recomputing them
        result = evolve(space, cached, budget=budget, seed=seed)
        first = next((n for n, best in result.history if best <= scores[optimum]), None)
        hits += result.best_genome == optimum
        print(f"seed {seed}: best {result.best_genome} score {result.best_score:.3f} "
              f"found_optimum={result.best_genome == optimum} at_evaluation={first} of budget {budget}")
    print(f"evolutionary search: {hits} of 5 seeds found the optimum with a budget of {budget} "
          f"({100 * budget / len(scores):.0f} % of the exhaustive evaluations)")


if __name__ == "__main__":
    main()
