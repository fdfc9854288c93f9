"""Sled and runner models."""
