"""The monopod simulated: the engine-neutral scene (actuator, settings, trajectory,
metrics), PyBullet, MuJoCo (neither imports the other) and the force-plate rigs.
"""
