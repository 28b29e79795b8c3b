"""Metrics of MODEL.md §13."""
