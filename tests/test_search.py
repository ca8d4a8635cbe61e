"""Evolutionary search over genomes: valid individuals only, and it finds a known optimum."""

from __future__ import annotations

import random

from ashev.cli import main
from ashev.genome import enumerate_genomes, load_space
from ashev.search import evolve, mutate, random_genome

SPACE = load_space("thesis")
VALID = set(enumerate_genomes(SPACE))


def test_random_genomes_and_mutants_are_valid():
    rng = random.Random(3)
    starts = {random_genome(SPACE, rng) for _ in range(50)}
    assert starts <= VALID and len(starts) > 5
    for genome in sorted(starts):
        for _ in range(10):
            child = mutate(SPACE, genome, rng)
            assert child in VALID and child != genome
            genome = child


def test_finds_the_optimum_of_a_known_landscape_within_a_quarter_of_the_space():
    # Distance to a hidden target genome: the search knows nothing but the scores.
    target = sorted(VALID)[200]

    def distance(genome):
        return sum(a != b for a, b in zip(genome, target))

    budget = len(VALID) // 4
    results = [evolve(SPACE, distance, budget=budget, seed=seed) for seed in range(5)]
    assert sum(r.best_genome == target for r in results) >= 4
    assert all(r.evaluations <= budget for r in results)
    assert evolve(SPACE, distance, budget=budget, seed=1).best_genome == results[1].best_genome  # reproducible


def test_search_command(capsys):
    argv = ["search", "thesis", "--cycle", "hwfet_start", "--budget", "4", "--grid", "bat.soc=51",
            "--points", "ice.shaft.torque=5", "--points", "ice.shaft.speed=5"]
    assert main(argv) == 0
    out = capsys.readouterr().out.splitlines()
    assert out[0].startswith("best: ") and out[0].split()[1] in VALID
    assert out[2].startswith("evaluations: 4")
    assert main([*argv[:-2], "--points", "ice.shaft.speed"]) == 2
