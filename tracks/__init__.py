"""Tracks: survey data of the thesis (app. E), track geometry and meshes.

>>> from tracks import get_track, TRACK_SPECS
>>> track = get_track("calgary-c3-c4:const")
>>> round(track.mean_slope_deg, 2)
4.59
"""

from tracks.track import (
    DEFAULT_KINK_RADIUS_M,
    TRACK_SPECS,
    CrossSection,
    KinkArc,
    Segment,
    Track,
    get_track,
)

__all__ = [
    "DEFAULT_KINK_RADIUS_M",
    "TRACK_SPECS",
    "CrossSection",
    "KinkArc",
    "Segment",
    "Track",
    "get_track",
]
