"""Integration engines: compiled Dormand–Prince (numba), the Huxley bin scheme, SciPy and CasADi evaluations."""
