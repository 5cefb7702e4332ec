"""Plumbing: the configuration and its validation, provenance of results files, logs, the paper's
LaTeX extract, argument checks, the import closure of a rule, and the query language that reads a
value from a results file.
"""
