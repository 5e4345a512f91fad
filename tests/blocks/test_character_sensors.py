"""!CharacterSensors alone: its vector against the plant's own poses, COM and contact forces."""

import numpy as np
import pytest
from pydrake.common.value import AbstractValue

from hydrowalk.control.sensors import CharacterSensors, SensorLayout
from hydrowalk.model.poses import set_start_state
from tests.blocks.harness import build_alone


@pytest.fixture(scope="module")
def alone():
    return build_alone(CharacterSensors())


def fix_from_plant(alone, ctx) -> None:
    plant, pc = alone.plant, alone.plant_context
    for name, port in (
        ("body_poses", plant.get_body_poses_output_port()),
        ("body_spatial_velocities", plant.get_body_spatial_velocities_output_port()),
        ("contact_results", plant.get_contact_results_output_port()),
    ):
        alone.system.GetInputPort(name).FixValue(ctx, AbstractValue.Make(port.Eval(pc)))


def test_poses_velocities_and_com_are_the_plants(alone):
    plant, model, pc = alone.plant, alone.model, alone.plant_context
    rng = np.random.default_rng(0)
    set_start_state(plant, pc, model, "walking")
    q = plant.GetPositions(pc)
    q[4:7] += [0.3, -0.2, 0.5]  # lifted clear of the floor: no contact
    q[7:] += rng.normal(0, 0.1, q.size - 7)
    plant.SetPositions(pc, q)
    plant.SetVelocities(pc, rng.normal(0, 0.5, plant.num_velocities()))
    ctx = alone.context()
    fix_from_plant(alone, ctx)
    sv = SensorLayout(len(model.body_names())).unpack(alone.eval(ctx, "sensors"))
    for i, name in enumerate(model.body_names()):
        body = model.bodies[name]
        X = plant.EvalBodyPoseInWorld(pc, body)
        V = plant.EvalBodySpatialVelocityInWorld(pc, body)
        np.testing.assert_allclose(sv.R[i], X.rotation().matrix(), atol=1e-12, err_msg=name)
        np.testing.assert_allclose(sv.p[i], X.translation(), atol=1e-12, err_msg=name)
        np.testing.assert_allclose(sv.w[i], V.rotational(), atol=1e-12, err_msg=name)
        np.testing.assert_allclose(sv.v[i], V.translational(), atol=1e-12, err_msg=name)
    np.testing.assert_allclose(sv.com, plant.CalcCenterOfMassPositionInWorld(pc, [model.instance]), atol=1e-12)
    np.testing.assert_allclose(sv.com_velocity, plant.CalcCenterOfMassTranslationalVelocityInWorld(pc, [model.instance]), atol=1e-12)
    np.testing.assert_array_equal(np.r_[sv.foot_force, sv.heel_toe_force, sv.foot_cop], 0.0)


def test_standing_feet_carry_the_contact_force_symmetrically(alone):
    """Standing (a left-right symmetric pose) 2 mm into the floor: each foot carries half the total
    vertical contact force, heel plus front make up each foot, and the centres of pressure mirror."""
    plant, model, pc = alone.plant, alone.model, alone.plant_context
    set_start_state(plant, pc, model, "standing")
    q = plant.GetPositions(pc)
    q[6] -= 0.002
    plant.SetPositions(pc, q)
    plant.SetVelocities(pc, np.zeros(plant.num_velocities()))
    contacts = plant.get_contact_results_output_port().Eval(pc)
    total = sum(
        abs(contacts.point_pair_contact_info(i).contact_force()[2]) for i in range(contacts.num_point_pair_contacts())
    )
    assert contacts.num_point_pair_contacts() >= 4 and total > 100.0
    ctx = alone.context()
    fix_from_plant(alone, ctx)
    sv = SensorLayout(len(model.body_names())).unpack(alone.eval(ctx, "sensors"))
    assert sv.foot_force.sum() == pytest.approx(total, rel=1e-9)
    assert sv.foot_force[0] == pytest.approx(sv.foot_force[1], rel=1e-6)
    np.testing.assert_allclose(sv.heel_toe_force.reshape(2, 2).sum(axis=1), sv.foot_force, rtol=1e-12)
    assert np.all(sv.heel_toe_force > 0)
    cop = sv.foot_cop.reshape(2, 2)
    assert cop[0, 0] == pytest.approx(cop[1, 0], abs=1e-9) and cop[0, 1] == pytest.approx(-cop[1, 1], abs=1e-9)
    # Each foot's centre of pressure lies inside the hull of its contact points (foot frame).
    foot = plant.EvalBodyPoseInWorld(pc, model.bodies["l_foot"])
    xs = [
        (foot.inverse() @ contacts.point_pair_contact_info(i).contact_point())[0]
        for i in range(contacts.num_point_pair_contacts())
        if (foot.inverse() @ contacts.point_pair_contact_info(i).contact_point())[1] > -0.05
    ]
    assert min(xs) - 1e-9 <= cop[0, 0] <= max(xs) + 1e-9


def test_more_foot_contacts_than_its_buffers_hold_give_the_same_vector(alone):
    """Buffers for one contact, four or more contacts standing: the block makes room for all of them
    and its vector is the one it computes with room to spare, every contact counted."""
    plant, model, pc = alone.plant, alone.model, alone.plant_context
    set_start_state(plant, pc, model, "standing")
    q = plant.GetPositions(pc)
    q[6] -= 0.002
    plant.SetPositions(pc, q)
    plant.SetVelocities(pc, np.zeros(plant.num_velocities()))
    ctx = alone.context()
    fix_from_plant(alone, ctx)
    roomy = alone.eval(ctx, "sensors").copy()
    alone.system.reserve_contacts(1)
    ctx = alone.context()
    fix_from_plant(alone, ctx)
    np.testing.assert_array_equal(alone.eval(ctx, "sensors"), roomy)
    count = plant.get_contact_results_output_port().Eval(pc).num_point_pair_contacts()
    assert count >= 4 and alone.system._codes.shape[0] == count
