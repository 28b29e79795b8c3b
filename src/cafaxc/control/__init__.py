"""Optimal control: which excitation makes a model produce a target force (CasADi direct collocation + IPOPT)."""
