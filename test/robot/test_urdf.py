"""The URDF's collision elements are the planner's collision model (robot/urdf.py)."""

from pathlib import Path
from xml.etree import ElementTree

import numpy as np
import pinocchio as pin
import pytest

from hdrrt_ros.robot.scene import DualArmScene

URDF = Path(__file__).resolve().parents[2] / 'urdf' / 'dual_ur5.urdf'
N_CONFIGURATIONS = 1000


def _urdf_geometry() -> tuple[pin.Model, pin.GeometryModel, list[str]]:
    """Build pinocchio's collision model of the URDF; name each object's planner shape.

    pinocchio names the objects ``<link>_<k>`` in the order of the link's
    ``<collision>`` elements, which carry the shape name (a capsule's end
    spheres ``<shape>_end_a``/``_end_b``).
    """
    model = pin.buildModelFromUrdf(str(URDF))
    gm = pin.buildGeomFromUrdf(model, str(URDF), pin.COLLISION)
    names = {link.get('name'): [c.get('name') for c in link.findall('collision')]
             for link in ElementTree.parse(URDF).getroot().findall('link')}
    shapes, seen = [], {}
    for obj in gm.geometryObjects:
        link = model.frames[obj.parentFrame].name
        k = seen.get(link, 0)
        seen[link] = k + 1
        shapes.append(names[link][k].removesuffix('_end_a').removesuffix('_end_b'))
    return model, gm, shapes


@pytest.fixture(scope='module')
def scene():
    return DualArmScene()


def test_capsules_are_read_as_capsules_with_the_planner_placements(scene):
    model, gm, shapes = _urdf_geometry()
    planner = {o.name: o for o in scene.robot.geometry_model.geometryObjects}
    assert set(shapes) == set(planner)
    kinds = {}
    for obj, shape in zip(gm.geometryObjects, shapes):
        ours = planner[shape]
        kinds.setdefault(shape, []).append(type(obj.geometry).__name__)
        if type(obj.geometry) is type(ours.geometry):
            np.testing.assert_allclose(obj.placement.homogeneous, ours.placement.homogeneous,
                                       rtol=0, atol=1e-15)
            assert model.frames[obj.parentFrame].name == \
                scene.robot.model.frames[ours.parentFrame].name
        else:  # a capsule's end sphere, inside the capsule
            assert type(ours.geometry).__name__ == 'Capsule'
            assert type(obj.geometry).__name__ == 'Sphere'
            assert obj.geometry.radius == ours.geometry.radius
    for shape, found in kinds.items():
        expected = type(planner[shape].geometry).__name__
        assert found == ([expected, 'Sphere', 'Sphere'] if expected == 'Capsule' else
                         [expected]), shape


def test_urdf_collision_distances_equal_the_planner_model(scene, rng):
    # every pair the planner checks: the minimum over the URDF objects of its two shapes
    robot = scene.robot
    model, gm, shapes = _urdf_geometry()
    parts: dict[str, list[int]] = {}
    for k, shape in enumerate(shapes):
        parts.setdefault(shape, []).append(k)
    owner = []
    for p, (a, b) in enumerate(scene.pairs):
        for i in parts[a]:
            for j in parts[b]:
                gm.addCollisionPair(pin.CollisionPair(i, j))
                owner.append(p)
    owner = np.asarray(owner)
    data, gd = model.createData(), pin.GeometryData(gm)
    for req in gd.distanceRequests:
        req.gjk_tolerance = req.epa_tolerance = 1e-9   # as the planner's scene
    q = rng.uniform(robot.lower, robot.upper, (N_CONFIGURATIONS, robot.n_joints))
    expected = scene.pair_distances(q)
    got = np.full_like(expected, np.inf)
    for n, x in enumerate(q):
        pin.computeDistances(model, data, gm, gd, robot.to_pinocchio(x))
        np.minimum.at(got[n], owner, [r.min_distance for r in gd.distanceResults])
    assert (expected < 0).any() and (expected > 0).any()  # contacts and clearances
    np.testing.assert_allclose(got, expected, rtol=0, atol=1e-9)
