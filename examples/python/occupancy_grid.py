#!/usr/bin/env python3
"""Worked example: factor graphs with numpy tables in and numpy marginals out.

A robot keeps a 2 x 3 occupancy grid: each cell is free or occupied, neighbouring cells
tend to agree (walls and furniture are bigger than a cell), and a noisy range sensor
gives, for some cells, how much more likely its reading is if the cell is occupied.
The steps: variables, factors from numpy arrays, soft evidence as arrays, exact
marginals (junction tree) and loopy BP with its settings as keyword arguments, and the
marginals back as arrays. The grid has loops, so BP is close to, not equal to, the
exact answer; the last step checks the exact one against a brute-force enumeration
written here with numpy.einsum.

  PYTHONPATH=build/python python3 examples/python/occupancy_grid.py
"""
import string
import sys

import numpy as np

import loci

ROWS, COLS = 2, 3
# Neighbours agree: table[a, b] for the states (free, occupied) of two adjacent cells.
AGREE = np.array([[2.0, 0.5],
                  [0.5, 2.0]])
# Occupied cells are the minority before anything is sensed.
PRIOR = np.array([0.6, 0.4])
# The sensor's likelihoods (free, occupied) for the cells it looked at.
READINGS = {(0, 0): [0.1, 0.9], (0, 2): [0.9, 0.2], (1, 1): [0.3, 0.8]}


def name(r, c):
    return f"cell_{r}_{c}"


def neighbour_pairs():
    """Every pair of cells that share an edge, each once."""
    for r in range(ROWS):
        for c in range(COLS):
            if c + 1 < COLS:
                yield (r, c), (r, c + 1)
            if r + 1 < ROWS:
                yield (r, c), (r + 1, c)


def build():
    g = loci.FactorGraph()
    for r in range(ROWS):
        for c in range(COLS):
            g.add_variable(name(r, c), ["free", "occupied"])   # returns the id, 0, 1, ...
            g.add_factor([name(r, c)], PRIOR)                  # a 1-d array: one axis
    for a, b in neighbour_pairs():
        g.add_factor([name(*a), name(*b)], AGREE)              # table[state of a, state of b]
    return g


def evidence():
    """Soft evidence: a variable's name -> an array of likelihood weights, one per state."""
    return {name(*cell): np.array(w) for cell, w in READINGS.items()}


def enumerate_marginals(g, ev):
    """P(cell occupied) for every cell, by summing the joint with numpy.einsum: one letter
    per variable, the factors' tables (g.factor(i).table, axes in the order of
    g.factor(i).variables) and the evidence as one more unary table each."""
    letters = string.ascii_letters[:g.num_variables]
    operands, subscripts = [], []
    for f in g.factors:
        operands.append(f.table)
        subscripts.append("".join(letters[v] for v in f.variables))
    for var, weights in ev.items():
        operands.append(weights)
        subscripts.append(letters[g.id(var)])
    joint = np.einsum(",".join(subscripts) + "->" + letters, *operands)
    joint /= joint.sum()
    return np.array([joint.sum(axis=tuple(a for a in range(g.num_variables) if a != v))[1]
                     for v in range(g.num_variables)])


def solve():
    """The occupancy map (a ROWS x COLS array of P(occupied)) three ways."""
    g, ev = build(), evidence()
    exact = loci.infer(g, ev, method="jt")
    bp = loci.infer(g, ev, method="bp", schedule="residual", damping=0.1, tolerance=1e-12,
                    max_iterations=1000, log_domain=False)
    occupied = lambda result: np.array([result.marginal(name(r, c))[1]
                                        for r in range(ROWS) for c in range(COLS)]).reshape(ROWS, COLS)
    return {"graph": g, "exact": exact, "bp": bp, "exact_map": occupied(exact), "bp_map": occupied(bp),
            "enumerated_map": enumerate_marginals(g, ev).reshape(ROWS, COLS)}


def main():
    s = solve()
    np.set_printoptions(precision=4, suppress=True)
    print(s["graph"])
    print("P(occupied), exact (junction tree):")
    print(s["exact_map"])
    print(f"P(occupied), loopy BP ({s['bp'].stop_reason} after {s['bp'].iterations} passes):")
    print(s["bp_map"])
    print(f"log Z: exact {s['exact'].log_z:.6f}, Bethe {s['bp'].log_z:.6f}")
    print("every marginal as an array, by name:", {k: v.round(3) for k, v in s["exact"].named_marginals().items()})
    gap = np.abs(s["exact_map"] - s["enumerated_map"]).max()
    print(f"largest |junction tree - enumeration| = {gap:.2e}")
    return 0 if gap < 1e-10 and s["bp"].converged else 1


if __name__ == "__main__":
    sys.exit(main())
