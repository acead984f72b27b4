"""The leg, whatever its paper: kinematics and the monopod's parameters, the statics, the
geometric construction (three joints and N joints), the simulated body and robot files.
Imports nothing else of :mod:`repro.takuma`.
"""
