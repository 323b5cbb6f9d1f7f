"""Steady equilibria with the one loads function: every branch, classified, with stability.

``solve_equilibrium`` returns the state chosen by the documented rule (the fastest stable one
by default) among every distinct state found from a documented set of starts
(dvpp.equilibrium.search); ``solve_depowered`` also searches the sail's flat and reef.
"""

from dvpp.equilibrium.problem import (DEG, KN, RESIDUAL_TOL, T_STEADY, Equilibrium,
                                      EquilibriumNotFound, SteadyProblem)
from dvpp.equilibrium.search import (BRANCHES, classify, find_equilibria, select,
                                     solve_case_equilibrium, solve_depowered,
                                     solve_equilibrium)

__all__ = ["DEG", "KN", "RESIDUAL_TOL", "T_STEADY", "BRANCHES", "Equilibrium",
           "EquilibriumNotFound", "SteadyProblem", "classify", "find_equilibria", "select",
           "solve_case_equilibrium", "solve_depowered", "solve_equilibrium"]
