"""The theory of tendon-driven mechanisms: Jacobians, bias forces and classes, the design
method, routings and the atlas of small mechanisms.
"""
