"""Takuma 2020's figures and the status of each of its claims.
"""
