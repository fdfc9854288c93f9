"""Track geometry: MuJoCo collision pieces and display meshes.

MuJoCo collides a mesh geom as its convex hull (a U-channel becomes a lid) and height
fields gave accelerations off by 0.4-1.1 % (``../shared/NOTES.md``). The track is
therefore built from convex boxes only:

* along ``s`` the profile is cut by :meth:`tracks.track.Track.breaks`: one piece per
  straight run (coplanar segments merged) and short chords on each rounded kink; every
  piece's top face joins the profile points at its two ends, so the ice surface the sled
  rests on is the flat top of the floor boxes;
* across the track each piece has a floor box, two wall boxes (``"channel"``), or, for
  the Ice House (``"grooves"``), three flat floor boxes and a row of thin boxes whose top
  faces form a polygon circumscribed about each 6.5 mm groove (an odd number of facets,
  so the bottom facet is tangent to the circle at the groove bottom and a runner centred
  in the groove rests on that facet only).

The display mesh sweeps the same cross-section polyline along the same breaks, on the
exact (rounded) profile.
"""

from __future__ import annotations

import itertools
import math
import os
import tempfile
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from tracks.track import CrossSection, Track

#: Longest collision/display piece on a rounded kink [m]. Measured (docs/tracks.md): a
#: MuJoCo capsule longer than the box it lies on loses contacts (load swings 0.26-6x), so
#: pieces must be longer than any runner geom; 0.5 m pieces give chord angles of
#: 0.5 m / R (1.5e-4 rad at R = 3300 m).
DEFAULT_ARC_PIECE_M = 0.5
#: Thickness of the thin boxes forming the groove facets, outwards from the facet [m].
GROOVE_FACET_THICKNESS_M = 0.01
ICE_RGBA = (0.82, 0.9, 0.97, 1.0)
WALL_RGBA = (0.7, 0.75, 0.8, 1.0)


@dataclass(frozen=True)
class SectionBox:
    """A convex piece of the cross-section: a rectangle in the (y, n) plane.

    Attributes
    ----------
    role : str
        ``"floor"``, ``"wall"`` or ``"groove"``.
    y_m, n_m : float
        Centre, lateral and along the surface normal (0 = ice surface) [m].
    half_width_m, half_thickness_m : float
        Half extents across the track and along the (rolled) normal [m].
    roll_rad : float
        Rotation about the track tangent (groove facets) [rad].
    """

    role: str
    y_m: float
    n_m: float
    half_width_m: float
    half_thickness_m: float
    roll_rad: float = 0.0


def _rectangle(role: str, y0: float, y1: float, n0: float, n1: float) -> SectionBox:
    return SectionBox(role, 0.5 * (y0 + y1), 0.5 * (n0 + n1), 0.5 * (y1 - y0), 0.5 * (n1 - n0))


def groove_polygon(cs: CrossSection, centre_y_m: float) -> np.ndarray:
    """Vertices of the polygonal groove, from its left edge to its right edge.

    Parameters
    ----------
    cs : CrossSection
        A ``"grooves"`` cross-section (radius, depth, facet count).
    centre_y_m : float
        Lateral position of the groove's axis [m].

    Returns
    -------
    ndarray, shape (groove_facets + 1, 2)
        (y, n) [m]; the end vertices lie on the ice surface (n = 0).

    Notes
    -----
    Facet j is tangent to the circle of radius r centred at n = r - d (d = depth) at
    the angle j * step from the bottom, j = -m..m, step = 2 acos((r - d) / r) / (2m + 1);
    consecutive tangents meet at radius r / cos(step / 2); the outer facets are cut at
    the ice surface. The polygon lies outside the circle by at most r (1/cos(step/2) - 1)
    (0.15 mm for 7 facets on 6.5 mm).
    """
    r, d, n_facets = cs.groove_radius_m, cs.groove_depth_m, cs.groove_facets
    if not (0.0 < d < r and n_facets % 2 == 1):
        raise ValueError(
            f"groove needs 0 < depth < radius and an odd facet count, got depth {d} m, "
            f"radius {r} m, {n_facets} facets"
        )
    centre_n = r - d
    edge = math.acos(centre_n / r)
    m = n_facets // 2
    step = 2.0 * edge / n_facets
    corners = (np.arange(-m, m) + 0.5) * step  # between facets j and j+1
    rho = r / math.cos(0.5 * step)
    inner = np.stack([centre_y_m + rho * np.sin(corners), centre_n - rho * np.cos(corners)], 1)
    # Outer facets (angle +-m step) cut at n = 0: tangent line through the tangent point.
    alpha = m * step
    tangent_n = centre_n - r * math.cos(alpha)
    run = -tangent_n / math.tan(alpha) if m > 0 else math.sqrt(r * r - centre_n * centre_n)
    tangent_y = r * math.sin(alpha)
    left = (centre_y_m - tangent_y - run, 0.0)
    right = (centre_y_m + tangent_y + run, 0.0)
    return np.vstack([left, inner, right])


def _groove_centres(cs: CrossSection) -> tuple[float, float]:
    return (-0.5 * cs.groove_spacing_m, 0.5 * cs.groove_spacing_m)


def section_boxes(cs: CrossSection) -> list[SectionBox]:
    """Convex pieces of a cross-section.

    Parameters
    ----------
    cs : CrossSection

    Returns
    -------
    list of SectionBox
    """
    half_w, floor = 0.5 * cs.floor_width_m, cs.floor_thickness_m
    if cs.kind == "sheet":
        return [_rectangle("floor", -half_w, half_w, -floor, 0.0)]
    if cs.kind == "channel":
        t, h = cs.wall_thickness_m, cs.wall_height_m
        return [
            _rectangle("floor", -half_w, half_w, -floor, 0.0),
            _rectangle("wall", -half_w - t, -half_w, -floor, h),
            _rectangle("wall", half_w, half_w + t, -floor, h),
        ]
    if cs.kind != "grooves":
        raise ValueError(f"cross-section kind {cs.kind!r}; valid: sheet, channel, grooves")
    polygons = [groove_polygon(cs, y) for y in _groove_centres(cs)]
    edges = [-half_w, polygons[0][0, 0], polygons[0][-1, 0], polygons[1][0, 0]]
    edges += [polygons[1][-1, 0], half_w]
    if not np.all(np.diff(edges) > 0):
        raise ValueError("grooves do not fit in the floor width or overlap")
    boxes = [
        _rectangle("floor", a, b, -floor, 0.0)
        for a, b in zip(edges[::2], edges[1::2], strict=False)
    ]
    half_t = 0.5 * GROOVE_FACET_THICKNESS_M
    for poly in polygons:
        for (y0, n0), (y1, n1) in itertools.pairwise(poly):
            roll = math.atan2(n1 - n0, y1 - y0)  # rotation of the facet about +x
            # Box centre: facet midpoint moved half a thickness away from the groove void.
            out_y, out_n = math.sin(roll), -math.cos(roll)
            boxes.append(
                SectionBox(
                    "groove",
                    0.5 * (y0 + y1) + half_t * out_y,
                    0.5 * (n0 + n1) + half_t * out_n,
                    0.5 * math.hypot(y1 - y0, n1 - n0),
                    half_t,
                    roll,
                )
            )
    return boxes


def section_polyline(cs: CrossSection) -> np.ndarray:
    """The ice (and wall) surface of a cross-section, left to right, for display.

    Parameters
    ----------
    cs : CrossSection

    Returns
    -------
    ndarray, shape (N, 2)
        (y, n) [m].
    """
    half_w = 0.5 * cs.floor_width_m
    if cs.kind == "sheet":
        return np.array([[-half_w, 0.0], [half_w, 0.0]])
    if cs.kind == "channel":
        h = cs.wall_height_m
        return np.array([[-half_w, h], [-half_w, 0.0], [half_w, 0.0], [half_w, h]])
    polygons = [groove_polygon(cs, y) for y in _groove_centres(cs)]
    return np.vstack([[[-half_w, 0.0]], *polygons, [[half_w, 0.0]]])


@dataclass(frozen=True)
class Box:
    """A world-frame box geom.

    Attributes
    ----------
    name, role : str
    pos : ndarray (3,)
        Centre [m].
    quat : ndarray (4,)
        Orientation, MuJoCo order (w, x, y, z) [-].
    half_size : ndarray (3,)
        Half extents along the box axes (tangent, lateral, normal) [m].
    """

    name: str
    role: str
    pos: np.ndarray
    quat: np.ndarray
    half_size: np.ndarray


def collision_boxes(
    track: Track, *, prefix: str = "track", arc_piece_m: float = DEFAULT_ARC_PIECE_M
) -> list[Box]:
    """All convex collision pieces of a track, in world coordinates.

    Parameters
    ----------
    track : Track
    prefix : str
        Name prefix of the pieces.
    arc_piece_m : float
        Longest piece on a rounded kink [m].

    Returns
    -------
    list of Box
    """
    breaks = track.breaks(arc_piece_m)
    ends = track.point(breaks)
    section = section_boxes(track.cross_section)
    boxes = []
    for k, (a, b) in enumerate(itertools.pairwise(ends)):
        chord = b - a
        length = float(np.hypot(chord[0], chord[2]))
        pitch = math.atan2(-chord[2], chord[0])  # descent angle of this chord
        normal = np.array([math.sin(pitch), 0.0, math.cos(pitch)])
        q_pitch = np.array([math.cos(0.5 * pitch), 0.0, math.sin(0.5 * pitch), 0.0])
        mid = 0.5 * (a + b)
        for j, sb in enumerate(section):
            q_roll = np.array([math.cos(0.5 * sb.roll_rad), math.sin(0.5 * sb.roll_rad), 0, 0])
            boxes.append(
                Box(
                    name=f"{prefix}_{sb.role}_{k:04d}_{j:02d}",
                    role=sb.role,
                    pos=mid + sb.y_m * np.array([0.0, 1.0, 0.0]) + sb.n_m * normal,
                    quat=_quat_mul(q_pitch, q_roll),
                    half_size=np.array([0.5 * length, sb.half_width_m, sb.half_thickness_m]),
                )
            )
    return boxes


def _quat_mul(p: np.ndarray, q: np.ndarray) -> np.ndarray:
    """Hamilton product p q (w, x, y, z): rotate by q, then by p."""
    w0, x0, y0, z0 = p
    w1, x1, y1, z1 = q
    return np.array(
        [
            w0 * w1 - x0 * x1 - y0 * y1 - z0 * z1,
            w0 * x1 + x0 * w1 + y0 * z1 - z0 * y1,
            w0 * y1 - x0 * z1 + y0 * w1 + z0 * x1,
            w0 * z1 + x0 * y1 - y0 * x1 + z0 * w1,
        ]
    )


def add_track_to_spec(
    spec,
    track: Track,
    *,
    prefix: str = "track",
    friction_free: bool = True,
    arc_piece_m: float = DEFAULT_ARC_PIECE_M,
) -> list[str]:
    """Add the track's convex collision pieces to ``spec.worldbody``.

    Parameters
    ----------
    spec : mujoco.MjSpec
        Model being built.
    track : Track
    prefix : str
        Name prefix of the geoms.
    friction_free : bool
        True: ``condim=1`` (frictionless; the simulator applies its own tangential
        forces). False: ``condim=3`` with MuJoCo's default friction.
    arc_piece_m : float
        Longest piece on a rounded kink [m].

    Returns
    -------
    list of str
        Names of the geoms added, in order along the track.

    Notes
    -----
    Boxes only (no mesh: it would collide as its convex hull; no hfield: inaccurate);
    ``contype = conaffinity = 1`` so any body with default collision bits touches them.
    """
    import mujoco

    names = []
    for box in collision_boxes(track, prefix=prefix, arc_piece_m=arc_piece_m):
        spec.worldbody.add_geom(
            name=box.name,
            type=mujoco.mjtGeom.mjGEOM_BOX,
            size=box.half_size,
            pos=box.pos,
            quat=box.quat,
            condim=1 if friction_free else 3,
            contype=1,
            conaffinity=1,
            rgba=WALL_RGBA if box.role == "wall" else ICE_RGBA,
        )
        names.append(box.name)
    return names


def display_mesh(track: Track, *, arc_piece_m: float = DEFAULT_ARC_PIECE_M):
    """Display mesh of the ice (and wall) surface, for rerun.

    Parameters
    ----------
    track : Track
    arc_piece_m : float
        Longest piece on a rounded kink [m].

    Returns
    -------
    trimesh.Trimesh
        Open swept surface (not watertight), faces oriented up / into the channel.
    """
    import trimesh

    breaks = track.breaks(arc_piece_m)
    origin, _, normal = track.frame(breaks)
    poly = section_polyline(track.cross_section)
    lateral = np.array([0.0, 1.0, 0.0])
    vertices = (
        origin[:, None, :]
        + poly[None, :, 0, None] * lateral
        + poly[None, :, 1, None] * normal[:, None, :]
    ).reshape(-1, 3)
    n_s, n_p = len(breaks), len(poly)
    i, j = np.meshgrid(np.arange(n_s - 1), np.arange(n_p - 1), indexing="ij")
    v00 = (i * n_p + j).ravel()
    v10, v01, v11 = v00 + n_p, v00 + 1, v00 + n_p + 1
    faces = np.concatenate([np.stack([v00, v10, v11], 1), np.stack([v00, v11, v01], 1)])
    return trimesh.Trimesh(vertices=vertices, faces=faces, process=False)


def export_mesh(track: Track, path, *, arc_piece_m: float = DEFAULT_ARC_PIECE_M) -> Path:
    """Write the display mesh as OBJ or binary STL, atomically.

    Parameters
    ----------
    track : Track
    path : str or Path
        Output file; the suffix (``.obj`` or ``.stl``) picks the format.
    arc_piece_m : float
        Longest piece on a rounded kink [m].

    Returns
    -------
    Path
        The file written.
    """
    path = Path(path)
    kind = path.suffix.lower().lstrip(".")
    if kind not in ("obj", "stl"):
        raise ValueError(f"{path}: mesh format from the suffix must be .obj or .stl")
    data = display_mesh(track, arc_piece_m=arc_piece_m).export(file_type=kind)
    if isinstance(data, str):
        data = data.encode()
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=path.name + ".", suffix=".tmp", dir=path.parent)
    try:
        with os.fdopen(fd, "wb") as fh:
            fh.write(data)
        os.replace(tmp, path)
    except BaseException:
        os.unlink(tmp)
        raise
    return path
