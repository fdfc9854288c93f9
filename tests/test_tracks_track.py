"""Track model: specs, profile against the survey rows, kink rounding, CLI."""

import json
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from sled.cli import main
from tracks import DEFAULT_KINK_RADIUS_M, TRACK_SPECS, get_track

SURVEYED = ["calgary-c1-c2", "calgary-c3-c4", "calgary-c5-c6", "calgary-c8-c9", "icehouse"]
ALL_SPECS = [*(s for s in TRACK_SPECS if "DEG" not in s), "incline:6.8", "incline:3:40"]


@pytest.mark.parametrize("spec", ALL_SPECS)
def test_every_spec_builds(spec):
    track = get_track(spec)
    assert track.segments[0].s_start_m == 0.0
    assert track.length_m == track.segments[-1].s_end_m
    np.testing.assert_allclose(track.point(0.0), [0.0, 0.0, 0.0], atol=1e-15)
    for a, b in zip(track.segments, track.segments[1:], strict=False):
        assert a.s_end_m == b.s_start_m


def test_unknown_spec_lists_valid_ones():
    with pytest.raises(ValueError, match="valid specs: calgary-c1-c2") as err:
        get_track("calgary-c6-c7")
    assert "incline:DEG[:LENGTH_M]" in str(err.value)
    with pytest.raises(ValueError, match="valid range"):
        get_track("incline:45")
    with pytest.raises(ValueError, match="must be numbers"):
        get_track("incline:steep")
    with pytest.raises(ValueError, match="kink_radius_m"):
        get_track("oval", kink_radius_m=-1.0)


@pytest.mark.parametrize("spec", SURVEYED)
@pytest.mark.parametrize("radius", [None, 0.0])
def test_height_and_slope_match_survey_rows(spec, radius):
    # Acceptance: within 1 mm and 0.01 deg of the survey rows outside the rounded kinks.
    # The survey heights are -sum L_i sin(theta_i) (positions read as along-track distance).
    track = get_track(spec, kink_radius_m=radius)
    s = np.linspace(0.0, track.length_m, 4001)
    off = ~track.on_arc(s)
    assert np.max(np.abs(track.height(s) - track.exact_height(s))[off]) < 1e-3
    seg_slopes = np.array([track.segments[i].slope_deg for i in track.segment_index(s)])
    assert np.max(np.abs(np.degrees(track.slope_rad(s)) - seg_slopes)[off]) < 0.01


@pytest.mark.parametrize(
    ("spec", "mean"),
    # Sec. 5.2.2, p. 119: "The track inclinations were 6.64, 4.59, 8.61, and 6.79 deg";
    # p. 115: Ice House 6.80 deg. Printed to 0.01 deg -> tolerance 0.005.
    [
        ("calgary-c1-c2:const", 6.64),
        ("calgary-c3-c4:const", 4.59),
        ("calgary-c5-c6:const", 8.61),
        ("calgary-c8-c9:const", 6.79),
        ("icehouse:const", 6.80),
    ],
)
def test_const_specs_reproduce_thesis_inclinations(spec, mean):
    assert abs(get_track(spec).mean_slope_deg - mean) <= 0.005


def test_kink_rounding_default_and_reduction():
    track = get_track("calgary-c8-c9")
    (arc,) = track.kink_arcs
    assert arc.radius_m == DEFAULT_KINK_RADIUS_M and not arc.reduced
    # v^2/R at 40 m/s is 5.00 % of g cos(8.61 deg) (the steepest section): the documented
    # choice of the default (rounded to 3300 m, hence the 0.01 %-point slack).
    ratio = 40.0**2 / DEFAULT_KINK_RADIUS_M / (9.80665 * math.cos(math.radians(8.61)))
    assert 0.049 < ratio <= 0.0501
    # The arc is a circle: slope changes linearly over R * dtheta.
    lo, hi = arc.s_range
    assert hi - lo == pytest.approx(DEFAULT_KINK_RADIUS_M * math.radians(6.81 - 6.65), rel=1e-12)
    assert track.curvature(0.5 * (lo + hi)) == pytest.approx(1 / DEFAULT_KINK_RADIUS_M)
    # E.5: 5.9 m last segment: the arc takes at most half of it and the radius shrinks.
    (arc5,) = get_track("calgary-c3-c4").kink_arcs
    assert arc5.reduced and 2 * arc5.half_length_m == pytest.approx(5.9)
    assert arc5.radius_m == pytest.approx(5.9 / math.radians(5.30 - 4.59))


def test_exact_kinks_have_no_arcs():
    track = get_track("calgary-c1-c2", kink_radius_m=0)
    assert all(a.half_length_m == 0 for a in track.kink_arcs)
    assert track.kinks == (9.9, 14.9, 19.9)
    np.testing.assert_allclose(
        track.height(track.length_m), track.exact_height(track.length_m), atol=1e-12
    )  # exact kinks: the survey profile itself


def test_out_of_range_s_raises():
    track = get_track("oval")
    with pytest.raises(ValueError, match=r"valid range \[0, 60\]"):
        track.height(60.5)


@settings(max_examples=60, deadline=None)
@given(st.sampled_from(SURVEYED), st.floats(0.0, 1.0), st.floats(-0.5, 0.5), st.floats(0, 0.3))
def test_frame_and_projection_invariants(spec, frac, lateral, up):
    track = get_track(spec)
    s = frac * track.length_m
    origin, tangent, normal = track.frame(s)
    # Unit, orthogonal, normal up; tangent is the derivative of the profile (finite
    # difference over 1 mm: error ~ kappa * h / 2 < 1e-5).
    assert np.linalg.norm(tangent) == pytest.approx(1.0, abs=1e-14)
    assert abs(tangent @ normal) < 1e-14 and normal[2] > 0
    h = 1e-3
    a, b = max(s - h, 0.0), min(s + h, track.length_m)
    fd = (track.point(b) - track.point(a)) / (b - a)
    np.testing.assert_allclose(fd, tangent, atol=1e-5)
    # project() inverts point + normal offset (Newton converges to ~1e-12 m).
    p = origin + [0, lateral, 0] + up * normal
    s2, y2, n2 = track.project(p)
    assert s2 == pytest.approx(s, abs=1e-9) and y2 == lateral and n2 == pytest.approx(up, abs=1e-9)


def test_cli_info_json(capsys):
    assert main(["track", "info", "calgary-c5-c6:const", "--json"]) == 0
    info = json.loads(capsys.readouterr().out)
    assert round(info["mean_slope_deg"], 2) == 8.61 and round(info["slope_std_deg"], 2) == 0.09
    assert len(info["segments"]) == 4 and info["length_m"] == pytest.approx(35.4)


def test_cli_errors(capsys):
    assert main(["track", "info", "nowhere"]) == 2
    assert "valid specs" in capsys.readouterr().err


def test_cli_export(tmp_path, capsys):
    import trimesh

    for flag, name in (("--obj", "t.obj"), ("--stl", "t.stl")):
        assert main(["track", "export", "calgary-c1-c2", flag, str(tmp_path / name)]) == 0
        mesh = trimesh.load(tmp_path / name, force="mesh")
        assert len(mesh.faces) > 0
    assert (tmp_path / "t.stl").read_bytes()[:5] != b"solid"  # binary STL
    assert main(["track", "export", "oval", "--obj", str(tmp_path / "t.ply")]) == 2
