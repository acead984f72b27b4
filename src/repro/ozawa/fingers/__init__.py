"""Ozawa's underactuated fingers: the model, the pins, the studies, the engine-neutral
scene, PyBullet and MuJoCo (neither imports the other) and the experiments.
"""
