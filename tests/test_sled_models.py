"""Sled models: masses and weight distribution (published), compile-and-step (no warnings)."""

import math

import mujoco
import pytest

from models.sled import AXLE_DISTANCE_M, SLED_KINDS, VALID_RANGES, build_sled_spec


@pytest.mark.parametrize(
    ("kind", "added", "mass", "front"),
    [
        ("2man", 0.0, 390.0, 0.44),  # 390 kg with crew, 44 % front (pp. 79-80)
        ("training", 0.0, 123.0, 0.44),  # 123 kg, 56 % rear (p. 66)
        ("training", 70.0, 193.0, 0.44),  # up to 70 kg added (p. 116)
    ],
)
def test_mass_and_centre_of_mass_published(kind, added, mass, front):
    spec, params = build_sled_spec(kind, added_mass_kg=added)
    model = spec.compile()
    # Exact up to float rounding: the masses are data and the balance body is solved for.
    assert params.mass_kg == pytest.approx(mass, rel=1e-12)
    assert model.body_subtreemass[model.body("sled").id] == pytest.approx(mass, rel=1e-12)
    expected_x = -0.5 * AXLE_DISTANCE_M + front * AXLE_DISTANCE_M
    assert params.com_x_m == pytest.approx(expected_x, abs=1e-9)


def test_mass_override_scales_parts_and_keeps_distribution():
    _, base = build_sled_spec("2man")
    _, heavy = build_sled_spec("2man", mass_kg=420.0)
    assert heavy.mass_kg == pytest.approx(420.0, rel=1e-12)
    assert heavy.com_x_m == pytest.approx(base.com_x_m, abs=1e-9)


def test_runner_geometry_applied():
    spec, params = build_sled_spec("2man", rocker_m=40.0, cross_radius_m=6e-3)
    assert params.rocker_m == 40.0
    for r in ("FL", "FR", "RL", "RR"):
        geom = spec.geom(f"runner_{r}")
        assert geom.size[0] == 6e-3 and geom.pos[2] == 6e-3  # capsule rests on z = 0
        assert geom.condim == 1


def test_bad_inputs_name_the_valid_range():
    with pytest.raises(ValueError, match="valid sleds: 2man, training"):
        build_sled_spec("4man")
    with pytest.raises(ValueError, match=r"added mass = 200.*\[0, 100\] kg"):
        build_sled_spec("training", added_mass_kg=200.0)
    with pytest.raises(ValueError, match="training sled only"):
        build_sled_spec("2man", added_mass_kg=30.0)
    with pytest.raises(ValueError, match="rocker"):
        build_sled_spec("2man", rocker_m=1.0)
    assert set(VALID_RANGES) >= {"added_mass_kg", "rocker_m", "cross_radius_m"}


@pytest.mark.parametrize("kind", SLED_KINDS)
def test_every_model_compiles_and_steps_10_s_without_warnings(kind):
    """menagerie convention: every model steps with no MuJoCo warning (on a flat floor)."""
    spec, _ = build_sled_spec(kind)
    spec.worldbody.add_geom(type=mujoco.mjtGeom.mjGEOM_PLANE, size=[50, 50, 1], condim=1)
    model = spec.compile()
    data = mujoco.MjData(model)
    mujoco.mj_resetDataKeyframe(model, data, model.key("home").id)
    data.qvel[0] = 2.0
    for _ in range(10_000):  # 10 s at the 1 ms step
        mujoco.mj_step(model, data)
    assert not data.warning.number.any()
    assert math.isfinite(data.qpos[0]) and abs(data.qpos[2]) < 1e-3  # still on the floor


@pytest.mark.parametrize("kind", ["2man", "training"])
def test_runners_sit_at_the_gauge_of_the_icehouse_grooves(kind):
    """One gauge for the sled and the Ice House grooves (0.67 m, FIBT rule, assumption)."""
    from tracks.track import RUNNER_GAUGE_M

    spec, params = build_sled_spec(kind)
    model = spec.compile()
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    assert params.gauge_m == RUNNER_GAUGE_M
    for axle in ("F", "R"):
        left = data.geom(f"runner_{axle}L").xpos
        right = data.geom(f"runner_{axle}R").xpos
        assert abs(left[1] - right[1]) == pytest.approx(RUNNER_GAUGE_M, abs=1e-9)
