"""Tracks: survey data of the thesis (app. E), track geometry and meshes."""
