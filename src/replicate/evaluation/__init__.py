"""Evaluation in unseen forests, Table II."""
