"""Numerical studies that know nothing of the scenes: refinement sweeps and their extrapolation.
"""
