"""MuJoCo collision geometry of the tracks, checked with small frictionless test bodies."""

import math

import mujoco
import numpy as np
import pytest

from tracks import TRACK_SPECS, get_track
from tracks.geometry import add_track_to_spec, collision_boxes, display_mesh, groove_polygon
from tracks.validation import (
    RUNNER_RADIUS_M,
    build_model,
    kink_crossing,
    place,
    slide,
)

ALL_SPECS = [*(s for s in TRACK_SPECS if "DEG" not in s), "incline:6.8"]


@pytest.mark.parametrize("spec", ALL_SPECS)
def test_compiles_and_steps_without_warnings(spec):
    track = get_track(spec)
    mspec = mujoco.MjSpec()
    names = add_track_to_spec(mspec, track)
    model = mspec.compile()
    assert model.ngeom == len(names)
    assert set(model.geom_type.tolist()) == {
        int(mujoco.mjtGeom.mjGEOM_BOX)
    }  # boxes only: no mesh/hfield
    assert set(model.geom_condim.tolist()) == {1}
    data = mujoco.MjData(model)
    for _ in range(10):
        mujoco.mj_step(model, data)
    assert all(data.warning[i].number == 0 for i in range(len(data.warning)))


@pytest.mark.parametrize("spec", ["calgary-c1-c2", "calgary-c5-c6", "icehouse", "oval"])
def test_floor_top_faces_follow_the_profile(spec):
    # Cross-check of two methods: the compiled box corners vs Track.point (machine precision).
    track = get_track(spec)
    mspec = mujoco.MjSpec()
    add_track_to_spec(mspec, track)
    model = mspec.compile()
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    breaks = track.breaks()
    floors = [i for i in range(model.ngeom) if "_floor_" in model.geom(i).name]
    per_piece = len(floors) // (len(breaks) - 1)
    for k in range(len(breaks) - 1):
        g = floors[k * per_piece]
        rot = data.geom_xmat[g].reshape(3, 3)
        half = model.geom_size[g]
        rear = data.geom_xpos[g] + rot @ [-half[0], 0, half[2]]
        front = data.geom_xpos[g] + rot @ [half[0], 0, half[2]]
        y = rear[1]
        np.testing.assert_allclose(rear, track.point(breaks[k], y), atol=1e-9)
        np.testing.assert_allclose(front, track.point(breaks[k + 1], y), atol=1e-9)


@pytest.mark.parametrize(
    "spec", ["calgary-c1-c2", "calgary-c3-c4", "calgary-c8-c9", "icehouse", "oval", "incline:6.8"]
)
def test_box_rests_on_the_ice_surface(spec):
    # Acceptance: within 0.5 mm of the ice (not on a hull: a channel hull would be 0.5 m up).
    # Rest penetration with MuJoCo's default solref is ~0.1 mm (../shared/NOTES.md).
    track = get_track(spec)
    model, data = build_model(track, "box")
    for frac in (0.2, 0.5, 0.8):
        place(model, data, track, frac * track.length_m, clearance_m=0.002)
        rec = slide(model, data, track, 0.3)
        assert rec.t[-1] == pytest.approx(0.3)  # stayed on the track
        assert np.max(np.abs(rec.gap[-50:])) < 5e-4
        assert abs(rec.lateral[-1]) < 1e-6


def test_runners_settle_in_the_icehouse_grooves():
    # Two 4.75 mm runner capsules released 1.5 mm off the groove axis (y = +-0.335 m) slide
    # into the 6.5 mm grooves: lowest point at the groove bottom (3.25 mm below the ice).
    track = get_track("icehouse")
    model, data = build_model(track, "runners")
    place(model, data, track, 5.0, lateral=0.0015, body="runners", clearance_m=0.001)
    rec = slide(model, data, track, 2.0, body="runners")
    assert abs(rec.lateral[-1]) < 3e-4
    bottom = rec.gap[-1]  # runner bottom relative to the flat ice level
    assert bottom == pytest.approx(-track.cross_section.groove_depth_m, abs=5e-4)


def test_groove_polygon_circumscribes_the_groove():
    cs = get_track("icehouse").cross_section
    poly = groove_polygon(cs, 0.335)
    r, d = cs.groove_radius_m, cs.groove_depth_m
    centre = np.array([0.335, r - d])
    dist = np.linalg.norm(poly - centre, axis=1)
    assert np.all(dist >= r - 1e-12)  # vertices outside the circle (circumscribed)
    # interior corners at r / cos(step / 2), step = 120 deg / facets; the end vertices lie
    # further out, where the outer facets meet the ice surface
    assert np.allclose(dist[1:-1], r / math.cos(math.pi / 3 / cs.groove_facets), rtol=1e-12)
    assert poly[0, 1] == 0 and poly[-1, 1] == 0 and poly[:, 1].min() == pytest.approx(-d)


def test_frictionless_incline_acceleration_is_g_sin_theta():
    # Acceptance: g sin(theta) within 1e-6 relative (condim=1 contacts: no tangential force).
    track = get_track("incline:6.8")
    model, data = build_model(track, "box")
    place(model, data, track, 5.0)
    rec = slide(model, data, track, 1.5)
    g = -model.opt.gravity[2]
    i0, i1 = np.searchsorted(rec.t, [0.5, 1.5 - 1e-9])
    accel = (rec.speed[i1] - rec.speed[i0]) / (rec.t[i1] - rec.t[i0])
    assert accel == pytest.approx(g * math.sin(math.radians(6.8)), rel=1e-6)


def test_display_mesh_matches_profile():
    track = get_track("calgary-c3-c4")
    mesh = display_mesh(track)
    assert len(mesh.faces) > 0
    # Floor vertices of the centreline-crossing strip lie on the profile (same function).
    breaks = track.breaks()
    grid = mesh.vertices.reshape(len(breaks), 4, 3)  # channel polyline: 4 points
    np.testing.assert_allclose(grid[:, 1], track.point(breaks, -0.7), atol=1e-12)
    assert mesh.vertices[:, 2].max() <= 0.5 + 1e-9  # wall tops at 0.5 m above s = 0
    assert len(collision_boxes(track)) % 3 == 0  # floor + 2 walls per piece


@pytest.mark.slow
@pytest.mark.xfail(strict=True, reason="MuJoCo box seams on rounded kinks: see docs/tracks.md")
@pytest.mark.parametrize(
    # Only E.6 and E.7 hold an unreduced arc (E.4, E.5: every arc reduced to fit).
    "spec",
    ["calgary-c5-c6", "calgary-c8-c9"],
)
def test_kink_crossing_normal_force_at_35_m_s(spec):
    # Acceptance: max |N / (m g cos theta) - 1| within 5 % where the arc fits (not reduced).
    # Measured values are in docs/tracks.md; today the chord boxes of the arcs give
    # load spikes (known gap), hence xfail(strict).
    result = kink_crossing(get_track(spec), 35.0)
    for kink in result["per_kink"]:
        if not kink["reduced"]:
            assert kink["max_dev_static"] < 0.05, kink
    assert RUNNER_RADIUS_M == 0.00475
