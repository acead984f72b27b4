"""Ozawa et al. 2014's printed tables and statements recomputed and reconstructed.
"""
