"""Experiment protocols (MODEL.md §11) and the paper's experiments built from them."""
