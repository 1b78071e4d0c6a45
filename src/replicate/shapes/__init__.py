"""The chambers' shapes, one module each (the Python side of a shape; its kernel side is a branch in
each primitive of :mod:`replicate.walls`): :data:`SHAPES`, kind -> the shape's module, which
:class:`replicate.geometry.Chamber` asks what differs between shapes; :data:`SPECS`, a config
``shape`` -> the builder of a Chamber's fields from its spec (``from_spec``).

A shape's module has KIND, SPECS and the functions of a chamber listed in :data:`QUERIES`; the config
schema's allowed ``chambers.*.shape`` values are the keys of :data:`SPECS` (filled in by replicate.config).
"""
from __future__ import annotations

from . import circle, polygon

SHAPES = {m.KIND: m for m in (polygon, circle)}
SPECS = {**circle.SPECS, **polygon.SPECS}
#: config shape -> the key its chamber spec needs and what is allowed there (replicate.config's check)
SPEC_NEEDS = {**circle.SPEC_NEEDS, **polygon.SPEC_NEEDS}
#: what each shape's module answers for a Chamber
QUERIES = (
    "perimeter", "area", "bounding_box", "corner_points", "reflex", "convex_cover", "signed_distance", "contains",
    "wall_nearest", "nearest_wall", "perimeter_coordinate", "exact_region_areas", "side_mm", "fit_disc",
)
