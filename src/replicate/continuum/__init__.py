"""Continuum models of the paper: the folded chain (appendix B), peeling (appendix C), the
admissibility of kinks (section VI), steady arches and the axially moving string.
"""
