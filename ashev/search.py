"""Evolutionary search over the genomes of a design space (thesis section 8.3.2, future work).

For spaces too large to enumerate, a (mu + lambda) evolution strategy walks the valid genomes:

* an individual is a canonical genome (a partition of the present instances' ports into
  nodes, per domain); the first population is drawn at random by construction;
* mutation moves one port to another node (or a new one), swaps two ports between nodes, or
  adds or removes an optional instance with all its ports; a mutant that breaks a heuristic
  rule (:func:`ashev.genome.violations`) is drawn again, so every individual is a valid
  topology and no evaluation is spent on an invalid one;
* a child that was already scored is mutated further (up to 20 edits) until it is new, so the
  search keeps exploring rather than resampling its neighbourhood;
* selection keeps the best ``mu`` of parents and children (ties by genome, so a seed gives
  one result);
* every evaluation is cached by canonical genome: isomorphs and revisits cost nothing, and
  the budget counts distinct evaluations.

The operators are the substance here and they are specific to partitions with validity rules;
a general library's loop (DEAP's ``eaMuPlusLambda``) evaluates by generation and cannot stop
at an evaluation budget, so the loop is ours (about forty lines).
"""

from __future__ import annotations

import random
from dataclasses import dataclass, field
from typing import Callable

from .genome import DesignSpace, Partition, canonical, genome_string, parse_genome, violations


@dataclass
class SearchResult:
    best_genome: str
    best_score: float
    evaluations: int
    generations: int
    history: list[tuple[int, float]] = field(default_factory=list)  # (evaluations, best score so far)


def _present(space: DesignSpace, partition: Partition) -> set[str]:
    return {space.columns[d][k].instance for d, nodes in partition.items() for n in nodes for k in n}


def random_genome(space: DesignSpace, rng: random.Random, tries: int = 100000) -> str:
    """A valid genome drawn by construction: random optional instances, random nodes."""
    optional = space.optional
    for _ in range(tries):
        present = set(space.spec.required) | {n for n in optional if rng.random() < 0.5}
        partition: Partition = {}
        for domain in space.domains:
            items = [k for k, c in enumerate(space.columns[domain]) if c.instance in present]
            blocks = rng.randint(1, max(1, min(space.nodes[domain], len(items) // 2)))
            nodes: list[list[int]] = [[] for _ in range(blocks)]
            for k in items:
                nodes[rng.randrange(blocks)].append(k)
            partition[domain] = nodes
        partition = canonical(partition)
        if not violations(space, partition):
            return genome_string(space, partition)
    raise RuntimeError(f"no valid genome of the {space.name!r} space found in {tries} random draws")


def mutate(space: DesignSpace, genome: str, rng: random.Random, tries: int = 1000) -> str:
    """A valid genome one or two random edits away from ``genome`` (never ``genome`` itself)."""
    base = parse_genome(space, genome)
    for _ in range(tries):
        partition = {d: [list(n) for n in nodes] for d, nodes in base.items()}
        for _ in range(rng.choice((1, 1, 2))):
            _edit(space, partition, rng)
        partition = canonical(partition)
        if not violations(space, partition):
            child = genome_string(space, partition)
            if child != genome:
                return child
    return genome


def _edit(space: DesignSpace, partition: Partition, rng: random.Random) -> None:
    kind = rng.random()
    present = _present(space, partition)
    if kind < 0.2 and space.optional:
        name = rng.choice(space.optional)
        if name in present:  # remove it, all its ports
            for domain, nodes in partition.items():
                cols = space.columns[domain]
                partition[domain] = [[k for k in n if cols[k].instance != name] for n in nodes]
        else:  # add it, each port on a random node (an existing one or a new one)
            for column in space.ports_of[name]:
                nodes = partition.setdefault(column.domain, [])
                k = space.columns[column.domain].index(column)
                target = rng.randrange(len(nodes) + 1)
                if target == len(nodes):
                    nodes.append([])
                nodes[target].append(k)
        return
    domain = rng.choice([d for d in space.domains if any(partition.get(d, []))])
    nodes = partition[domain]
    used = [(i, k) for i, n in enumerate(nodes) for k in n]
    i, k = rng.choice(used)
    if kind < 0.6:  # move one port to another node, or to a new one
        nodes[i].remove(k)
        target = rng.randrange(len(nodes) + 1)
        if target == len(nodes):
            nodes.append([])
        nodes[target].append(k)
    else:  # swap two ports of different nodes
        others = [(j, m) for j, m in used if j != i]
        if others:
            j, m = rng.choice(others)
            nodes[i].remove(k)
            nodes[j].remove(m)
            nodes[i].append(m)
            nodes[j].append(k)


def evolve(space: DesignSpace, evaluate: Callable[[str], float], *, budget: int, seed: int = 0,
           mu: int = 8, lam: int = 16) -> SearchResult:
    """Minimise ``evaluate(genome)`` over the valid genomes within ``budget`` distinct evaluations."""
    rng = random.Random(seed)
    scores: dict[str, float] = {}
    history: list[tuple[int, float]] = []

    def score(genome: str) -> float:
        if genome not in scores:
            scores[genome] = float(evaluate(genome))
            best = min(scores.values())
            history.append((len(scores), best))
        return scores[genome]

    population: list[str] = []
    for _ in range(10 * mu):
        if len(population) >= mu or len(scores) >= budget:
            break
        genome = random_genome(space, rng)
        if genome not in population:
            score(genome)
            population.append(genome)
    generations = 0
    stalled = 0
    while len(scores) < budget and stalled < 50:
        generations += 1
        before = len(scores)
        children = []
        for _ in range(lam):
            if len(scores) >= budget:
                break
            # Tournament of two for each parent: the better of two random members.
            a, b = rng.sample(population, 2) if len(population) > 1 else (population[0], population[0])
            parent = min((a, b), key=lambda g: (scores[g], g))
            child = mutate(space, parent, rng)
            for _ in range(20):  # a child already scored is mutated further: every child explores
                if child not in scores:
                    break
                child = mutate(space, child, rng)
            score(child)
            children.append(child)
        pool = sorted(set(population) | set(children), key=lambda g: (scores[g], g))
        population = pool[:mu]
        stalled = stalled + 1 if len(scores) == before else 0
    best = min(scores, key=lambda g: (scores[g], g))
    return SearchResult(best, scores[best], len(scores), generations, history)


def genome_evaluator(space: DesignSpace, cycle: str, *, grid=None, controls=None, scales=None):
    """``evaluate(genome)``: the Table 6.1 score of a genome on a cycle (as a screening stage)."""
    from .screen import StageSpec, evaluate_point, stage_task
    from .genome import topology_dict

    stage = StageSpec(name="search", cycle=cycle, grid=dict(grid or {}), controls=dict(controls or {}))

    def evaluate(genome: str) -> float:
        task = stage_task(topology_dict(space, genome), dict(scales or {}), stage, f"search:{genome}")
        return evaluate_point(task)["score"]

    return evaluate
