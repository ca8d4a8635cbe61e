"""Compiled inner loops of the dynamic programme (numba).

The cost-to-go of one step is stored per discrete state on a uniform grid of the continuous
state, with optional *boundary lines* (ETH DPM, Sundstrom and Guzzella 2009): the exact lowest
and highest feasible continuous state and their costs. Interpolation in a grid cell that holds a
boundary uses the boundary point instead of the infeasible grid point, so feasible regions do
not shrink by a cell at every step.

Infeasible entries hold ``BIG`` rather than infinity so that interpolation needs no branch for
them: anything at or above ``LIMIT`` is infeasible.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit, prange

BIG = 1e30
LIMIT = 1e20


@njit(cache=True, inline="always")
def interpolate(J, g, x, x0, h, inv_h, n, lbx, lbJ, ubx, ubJ):
    """Cost-to-go of discrete state ``g`` at continuous state ``x`` (``BIG`` if infeasible).

    ``lbx[g]``/``ubx[g]`` bound the feasible range (the grid's ends when the slice has no
    boundary line); a state past them by rounding only (1e-12) counts as on them.
    """
    lo = lbx[g]
    hi = ubx[g]
    if not (x >= lo):  # also catches NaN
        if x >= lo - 1e-12:
            x = lo
        else:
            return BIG
    if x > hi:
        if x <= hi + 1e-12:
            x = hi
        else:
            return BIG
    t = (x - x0) * inv_h
    j = int(t)
    if j > n - 2:
        j = n - 2
    w = t - j
    jl = J[g, j]
    jr = J[g, j + 1]
    xl = x0 + j * h
    xr = xl + h
    if lo > xl or hi < xr:
        # A boundary line inside this cell replaces the infeasible grid point next to it.
        if lo > xl:
            xl = lo
            jl = lbJ[g]
        if hi < xr:
            xr = hi
            jr = ubJ[g]
        span = xr - xl
        w = (x - xl) / span if span > 0 else 0.0
    value = jl + w * (jr - jl)
    return value if value < LIMIT else BIG


@njit(cache=True, parallel=True)
def backward_step(J_next, lbx, lbJ, ubx, ubJ, x0, h, next_state, cost, next_discrete, J_out):
    """One backward step for every discrete state and grid point.

    ``next_state[k, i]``: continuous state after control ``k`` from grid point ``i``, NaN
    where the control is infeasible there (controls by row, so that the inner loop walks
    memory contiguously). ``next_discrete[gi, k]``: next discrete state from discrete state
    ``gi``, -1 if not allowed. ``lbx``/``ubx`` bound the feasible range of each slice (the
    grid's ends when it has no boundary line) and ``lbJ``/``ubJ`` are the costs there.

    Cells without a boundary line take a branch-free linear interpolation; the one or two
    cells per slice that hold a boundary line take :func:`interpolate`.
    """
    G, n = J_out.shape
    M = cost.shape[0]
    inv_h = 1.0 / h
    chunks = 64 if n >= 256 else 1
    for gi in range(G):
        for c in prange(chunks):
            i0 = c * n // chunks
            i1 = (c + 1) * n // chunks
            best = np.full(i1 - i0, BIG)
            for k in range(M):
                g2 = next_discrete[gi, k]
                if g2 < 0:
                    continue
                ck = cost[k]
                lo = lbx[g2]
                hi = ubx[g2]
                jlo = int((lo - x0) * inv_h)
                jhi = int((hi - x0) * inv_h)
                row = next_state[k]
                for i in range(i0, i1):
                    x = row[i]
                    t = (x - x0) * inv_h
                    if x >= lo and x <= hi:
                        j = int(t)
                        if j > jlo and j < jhi:
                            a = J_next[g2, j]
                            value = ck + a + (t - j) * (J_next[g2, j + 1] - a)
                        else:
                            value = ck + interpolate(J_next, g2, x, x0, h, inv_h, n, lbx, lbJ, ubx, ubJ)
                    elif x == x:  # a bound missed by rounding only is handled there
                        value = ck + interpolate(J_next, g2, x, x0, h, inv_h, n, lbx, lbJ, ubx, ubJ)
                    else:
                        continue
                    if value < best[i - i0]:
                        best[i - i0] = value
            for i in range(i0, i1):
                v = best[i - i0]
                J_out[gi, i] = v if v < LIMIT else BIG


@njit(cache=True)
def evaluate_points(J_next, lbx, lbJ, ubx, ubJ, x0, h, gi, next_state, cost, next_discrete, out_value, out_arg):
    """Best control at arbitrary points: ``next_state[p, k]`` from point ``p`` of slice ``gi``.

    Ties go to the lowest control index, so results are reproducible.
    """
    P, M = next_state.shape
    n = J_next.shape[1]
    inv_h = 1.0 / h
    for p in range(P):
        best = BIG
        arg = -1
        for k in range(M):
            g2 = next_discrete[gi, k]
            if g2 < 0:
                continue
            value = cost[k] + interpolate(J_next, g2, next_state[p, k], x0, h, inv_h, n, lbx, lbJ, ubx, ubJ)
            if value < best:
                best = value
                arg = k
        out_value[p] = best if best < LIMIT else BIG
        out_arg[p] = arg if best < LIMIT else -1
