"""Takuma 2020's printed results recomputed: Tables 1–3, the symbolic check of Eqs.
(4)–(5), the monopod's robot file.
"""
