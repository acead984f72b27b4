import pytest

from repro.common.bullet import free_link, pybullet
from repro.ozawa.fingers.bullet import FingerWorld
from repro.ozawa.fingers.model import gripper_designs
from repro.ozawa.fingers.scene import GRASP_CYLINDER, OBSTACLE_FRICTION
from repro.takuma.leg.body import BodyParameters
from repro.takuma.paper.tables import routing_points
from repro.takuma.sim.bullet import LEG_LINKS, Monopod


def _two_link_body(client: int) -> int:
    box = pybullet.createCollisionShape(pybullet.GEOM_BOX, halfExtents=[0.1, 0.1, 0.1], physicsClientId=client)
    return pybullet.createMultiBody(
        1.0, box, -1, [0, 0, 1], linkMasses=[1.0], linkCollisionShapeIndices=[box], linkVisualShapeIndices=[-1],
        linkPositions=[[0, 0, 0.3]], linkOrientations=[[0, 0, 0, 1]], linkInertialFramePositions=[[0, 0, 0]],
        linkInertialFrameOrientations=[[0, 0, 0, 1]], linkParentIndices=[0], linkJointTypes=[pybullet.JOINT_REVOLUTE],
        linkJointAxis=[[0, 1, 0]], physicsClientId=client,
    )  # fmt: skip


def test_pybullet_drops_a_friction_given_with_damping():
    # The bug free_link works around (bullet3 #3314): if a PyBullet release fixes it,
    # this fails and the two calls can become one again.
    client = pybullet.connect(pybullet.DIRECT)
    try:
        body = _two_link_body(client)
        pybullet.changeDynamics(body, 0, lateralFriction=0.8, linearDamping=0.0, physicsClientId=client)
        assert pybullet.getDynamicsInfo(body, 0, physicsClientId=client)[1] == 0.5
        free_link(body, 0, client, 0.8)
        assert pybullet.getDynamicsInfo(body, 0, physicsClientId=client)[1] == 0.8
    finally:
        pybullet.disconnect(client)


@pytest.mark.parametrize("friction", [0.3, 1.0])
def test_the_monopod_touches_the_ground_with_the_stated_friction(params, friction):
    body = BodyParameters(friction=friction)
    with Monopod(params, routing_points(params, (-0.01, 0.09), (-0.03, 0.23)), body=body) as robot:
        links = [pybullet.getDynamicsInfo(robot.robot, link, physicsClientId=robot.client)[1] for link in LEG_LINKS]
        ground = pybullet.getDynamicsInfo(robot.ground, -1, physicsClientId=robot.client)[1]
    assert links == [1.0] * len(LEG_LINKS)
    assert ground == friction


def test_the_finger_touches_the_cylinder_with_the_stated_friction():
    with FingerWorld(gripper_designs()["a"], cylinder=GRASP_CYLINDER) as world:
        phalanges = {pybullet.getDynamicsInfo(world.robot, j, physicsClientId=world.client)[1] for j in world.joints}
        obstacle = pybullet.getDynamicsInfo(world.obstacle, -1, physicsClientId=world.client)[1]
    assert phalanges == {world.body.friction}
    assert obstacle == 1.0 == OBSTACLE_FRICTION
