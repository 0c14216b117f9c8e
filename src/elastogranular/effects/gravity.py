"""Gravity along -z on every particle."""

from __future__ import annotations

from . import Block


def gravity(g: float) -> Block:
    return Block("gravity", setup=(f"fix grav all gravity {g:.6g} vector 0 0 -1",))
