"""Figures of the paper's kind on any manifest dataset: accuracy tables, the disambiguation study, latency."""
