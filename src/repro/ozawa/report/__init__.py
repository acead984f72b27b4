"""Ozawa et al. 2014's figures and the status of each of its claims.
"""
