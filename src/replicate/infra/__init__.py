"""Plumbing: the configuration and its validation, provenance of results files, logs, the paper's
LaTeX extract, argument checks and the import closure of a rule.
"""
