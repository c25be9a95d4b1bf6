"""The presentation model: walls with openings cut, floors, ceilings, slabs, context and ground.

Internal coordinates: plan metres (x, y) and z metres above the ground, z up. Walls are built as
stacks of horizontal layers (between floor, sills, lintels and ceiling): each layer is the wall
footprint minus the openings active in it, so an opening is a real hole without boolean CSG.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass, field

import numpy as np
import shapely
from numpy.typing import NDArray
from shapely.geometry import Polygon
from shapely.geometry.base import BaseGeometry

from .openings import PlacedOpening, opening_details
from .plan import Level, Plan, Room
from .surfaces import (
    FloatArray,
    Prism,
    SurfaceSet,
    add_prism,
    densify,
    horizontal,
    polygons_of,
    ring_edges,
    side_quads,
)
from .walls import WallSegment

# Extra horizontal cuts (metres from floor and ceiling) so baked AO fades out near junctions.
AO_BANDS = (0.3,)
FLOOR_INSET = 0.35
GROUND_RING = 1.0
CONTEXT_CLOSING = 1.6
EDGE_PROBE = 1e-3


@dataclass
class Model:
    """Everything meshed for model.glb plus the solids that cast ambient occlusion."""

    surfaces: SurfaceSet = field(default_factory=SurfaceSet)
    occluders: list[Prism] = field(default_factory=list)
    outline: dict[str, BaseGeometry] = field(default_factory=dict)
    context: BaseGeometry = field(default_factory=Polygon)


@dataclass(frozen=True)
class _WallSystem:
    footprint: BaseGeometry
    top: float
    railing: bool
    openings: list[PlacedOpening]


def build_model(plan: Plan, segments: list[WallSegment], openings: list[PlacedOpening]) -> Model:
    """Mesh the whole home (plan metres, z up from the ground) and collect AO occluders."""
    model = Model()
    outdoor = {room.id: room.outdoor for room in plan.rooms}
    elevations = sorted(level.elevation for level in plan.levels)
    lowest = plan.level(min(plan.levels, key=lambda lv: lv.elevation).id)
    for level in plan.levels:
        _build_level(
            plan, level, segments, openings, outdoor=outdoor, model=model, elevations=elevations
        )
    context = model.outline.get(lowest.id, Polygon())
    _build_context(plan, lowest, context, model)
    return model


def _systems(
    level: Level, segments: list[WallSegment], openings: list[PlacedOpening]
) -> list[_WallSystem]:
    """Group a level's walls (plan metres) by height: full-height walls, then lower ones."""
    on_level = [s for s in segments if s.level == level.id]
    full = [s for s in on_level if s.kind != "railing" and s.top >= level.height - 1e-9]
    full_shape = shapely.union_all([s.footprint(caps=s.kind != "extra") for s in full])
    systems = [
        _WallSystem(
            full_shape,
            level.height,
            railing=False,
            openings=[o for o in openings if any(o.segment is s for s in full)],
        )
    ]
    taken: BaseGeometry = full_shape
    lower = sorted({s.top for s in on_level if s not in full}, reverse=True)
    for top in lower:
        members = [s for s in on_level if s not in full and s.top == top]
        shape = shapely.union_all([s.footprint(caps=s.kind != "extra") for s in members])
        shape = shape.difference(taken)
        taken = taken.union(shape)
        systems.append(
            _WallSystem(
                shape,
                top,
                railing=all(s.kind == "railing" for s in members),
                openings=[o for o in openings if any(o.segment is s for s in members)],
            )
        )
    return systems


def _breakpoints(top: float, openings: list[PlacedOpening]) -> list[float]:
    """Layer boundaries (metres above the floor): floor, sills, lintels, AO bands, wall top."""
    exact = {0.0, top}
    for opening in openings:
        for z in (opening.sill, opening.lintel):
            if 0.0 < z < top:
                exact.add(round(z, 6))
    bands = set()
    if top > 1.5:
        for band in AO_BANDS:
            for z in (band, top - band):
                if all(abs(z - other) > 0.1 for other in exact):
                    bands.add(z)
    return sorted(exact | bands)


# (room or None, kind, plan edge (ax, ay, bx, by)): one vertical strip of wall face.
type _EdgeKey = tuple[str | None, str, tuple[float, ...]]


@dataclass
class _LevelContext:
    """What the steps of one level share: its rooms (plan metres) and absolute floor z."""

    level: Level
    rooms: list[Room]
    shapes: dict[str, Polygon]
    all_rooms: BaseGeometry
    outdoor: dict[str, bool]

    @property
    def floor(self) -> float:
        return self.level.elevation


@dataclass
class _WallResult:
    """Wall footprints the floors, ceilings and slabs need (plan metres)."""

    at_floor: list[BaseGeometry] = field(default_factory=list)
    top_layer: BaseGeometry = field(default_factory=Polygon)
    footprint: BaseGeometry = field(default_factory=Polygon)


def _build_level(
    plan: Plan,
    level: Level,
    segments: list[WallSegment],
    openings: list[PlacedOpening],
    *,
    outdoor: dict[str, bool],
    model: Model,
    elevations: list[float],
) -> None:
    """Mesh one level (plan metres, z up from the ground): walls, openings, floors, slabs."""
    rooms = plan.rooms_on(level.id)
    shapes = {room.id: room.shape for room in rooms}
    ctx = _LevelContext(level, rooms, shapes, shapely.union_all(list(shapes.values())), outdoor)
    walls = _WallResult()
    for system in _systems(level, segments, openings):
        if not system.footprint.is_empty:
            _build_wall_system(ctx, system, model, walls)
    for opening in openings:
        if opening.segment.level == level.id:
            for prism in opening_details(opening, ctx.floor, outdoor):
                add_prism(model.surfaces, prism)
                if prism.occludes:
                    model.occluders.append(prism)
    _build_floors_and_ceilings(ctx, walls, model)
    _build_slabs(ctx, walls, model, lowest=ctx.floor <= elevations[0] + 1e-9)


def _build_wall_system(
    ctx: _LevelContext, system: _WallSystem, model: Model, walls: _WallResult
) -> None:
    """Mesh one wall system as a stack of layers, each cut by the openings active in it."""
    floor = ctx.floor
    zs = _breakpoints(system.top, system.openings)
    layers: list[BaseGeometry] = []
    # Splitting every layer at the openings' jambs gives vertices above and below each opening,
    # so baked AO can darken the wall under a window board and over a door.
    spans = shapely.union_all([o.cut() for o in system.openings]) if system.openings else None
    for z0, z1 in itertools.pairwise(zs):
        mid = (z0 + z1) / 2
        cuts = [o.cut() for o in system.openings if o.sill < mid < o.lintel]
        layer = system.footprint.difference(shapely.union_all(cuts)) if cuts else system.footprint
        layers.append(layer)
        model.occluders.append(_occluder(layer, floor + z0, floor + z1))
    if not system.railing and system.top >= ctx.level.height - 1e-9:
        walls.top_layer = layers[-1]
        walls.footprint = system.footprint
    walls.at_floor.append(layers[0])
    runs: dict[_EdgeKey, list[int]] = {}
    # Layers cut by the same openings have the same shape: split and trace them once.
    active = [
        frozenset(o.id for o in system.openings if o.sill < (z0 + z1) / 2 < o.lintel)
        for z0, z1 in itertools.pairwise(zs)
    ]
    traced: dict[frozenset[str], list[tuple[str | None, BaseGeometry, list[_EdgeKey]]]] = {}
    for k, layer in enumerate(layers):
        z0, z1 = floor + zs[k], floor + zs[k + 1]
        if active[k] not in traced:
            traced[active[k]] = _trace(layer, ctx, spans, system.railing)
        for _, _, keys in traced[active[k]]:
            for key in keys:
                runs.setdefault(key, []).append(k)
        # Horizontal faces only where the wall changes shape: tops under an opening or at
        # the wall top, soffits over an opening.
        top_open = layer if k + 1 == len(layers) else _changed(layer, layers[k + 1], active, k, 1)
        bottom_open = None if k == 0 else _changed(layer, layers[k - 1], active, k, -1)
        for room_id, part, _ in traced[active[k]]:
            kind = _wall_kind(room_id, system.railing)
            if top_open is not None:
                top_kind = "wall_top" if k + 1 == len(layers) and not system.railing else kind
                for polygon in polygons_of(part.intersection(top_open)):
                    model.surfaces.add(room_id, top_kind, horizontal(densify(polygon), z1, up=True))
            if bottom_open is not None:
                for polygon in polygons_of(part.intersection(bottom_open)):
                    model.surfaces.add(room_id, kind, horizontal(densify(polygon), z0, up=False))
    _emit_runs(model, runs, [floor + z for z in zs], _ao_rows(zs, system.top))


def _trace(
    layer: BaseGeometry, ctx: _LevelContext, spans: BaseGeometry | None, railing: bool
) -> list[tuple[str | None, BaseGeometry, list[_EdgeKey]]]:
    """Split a wall layer (plan metres) into room parts with the plan edges of their faces."""
    traced = []
    for room_id, part in _parts(layer, ctx.shapes, ctx.all_rooms, spans):
        kind = _wall_kind(room_id, railing)
        keys: list[_EdgeKey] = []
        for polygon in polygons_of(part):
            edges = ring_edges(densify(polygon))
            for edge in edges[_outer_edges(edges, layer)]:
                keys.append((room_id, kind, tuple(float(v) for v in np.round(edge.ravel(), 7))))
        traced.append((room_id, part, keys))
    return traced


def _changed(
    layer: BaseGeometry, other: BaseGeometry, active: list[frozenset[str]], k: int, step: int
) -> BaseGeometry | None:
    """Where ``layer`` has wall and the neighbouring layer ``k + step`` has none (plan metres)."""
    if active[k] == active[k + step]:
        return None  # cut by the same openings: the same shape
    exposed = layer.difference(other)
    return None if exposed.is_empty or exposed.area <= 1e-9 else exposed


def _ao_rows(zs: list[float], top: float) -> set[int]:
    """Breakpoints (indices into ``zs``) kept as vertex rows on every wall face for AO."""
    rows = set()
    for band in AO_BANDS:
        for target in (band, top - band):
            nearest = min(range(len(zs)), key=lambda i: abs(zs[i] - target))
            if abs(zs[nearest] - target) <= 0.1:
                rows.add(nearest)
    return rows


def _emit_runs(
    model: Model,
    runs: dict[_EdgeKey, list[int]],
    heights: list[float],
    rows: set[int],
) -> None:
    """Mesh side faces, merging an edge's faces in consecutive layers into one tall quad."""
    for (room_id, kind, edge), layers in runs.items():
        edges = np.array([[edge[0], edge[1]], [edge[2], edge[3]]])[None]
        start = layers[0]
        for index, layer in enumerate(layers):
            last = index + 1 == len(layers)
            if last or layers[index + 1] != layer + 1 or (layer + 1) in rows:
                quads = side_quads(edges, heights[start], heights[layer + 1])
                model.surfaces.add(room_id, kind, quads)
                if not last:
                    start = layers[index + 1]


def _build_floors_and_ceilings(ctx: _LevelContext, walls: _WallResult, model: Model) -> None:
    """Floors cover each room polygon (split where walls stand); ceilings where no wall is."""
    walls_at_floor = shapely.union_all(walls.at_floor) if walls.at_floor else Polygon()
    ceiling = ctx.floor + ctx.level.height
    for room in ctx.rooms:
        shape = ctx.shapes[room.id]
        for polygon in polygons_of(shape.difference(walls_at_floor)):
            for piece in _inset_rings(polygon):
                model.surfaces.add(room.id, "floor", horizontal(piece, ctx.floor, up=True))
        for polygon in polygons_of(shape.intersection(walls_at_floor)):
            model.surfaces.add(room.id, "floor", horizontal(polygon, ctx.floor, up=True))
        if not room.outdoor:
            for polygon in polygons_of(shape.difference(walls.top_layer)):
                for piece in _inset_rings(polygon):
                    model.surfaces.add(room.id, "ceiling", horizontal(piece, ceiling, up=False))


def _build_slabs(ctx: _LevelContext, walls: _WallResult, model: Model, *, lowest: bool) -> None:
    """The level's outline, its floor and ceiling slabs (AO only) and balcony slabs."""
    floor = ctx.floor
    indoor = [ctx.shapes[r.id] for r in ctx.rooms if not r.outdoor]
    outline = shapely.union_all([*indoor, walls.footprint]) if indoor else Polygon()
    outline = _fill_holes(outline)
    model.outline[ctx.level.id] = outline
    slab = ctx.level.slab_thickness
    ceiling = floor + ctx.level.height
    model.occluders.append(_occluder(outline, floor - slab, floor))
    model.occluders.append(_occluder(outline, ceiling, ceiling + slab))
    if not lowest:
        for polygon in polygons_of(outline):
            model.surfaces.add(None, "facade", side_quads(ring_edges(polygon), floor - slab, floor))
    for room in ctx.rooms:
        if not room.outdoor:
            continue
        for polygon in polygons_of(ctx.shapes[room.id].difference(outline)):
            prism = Prism(polygon, floor - slab, floor, None, "facade", cap_top=False)
            add_prism(model.surfaces, prism)
            model.occluders.append(prism)


def _build_context(plan: Plan, lowest: Level, outline: BaseGeometry, model: Model) -> None:
    """The block standing for the storeys below and a square ground plane (z = 0).

    The block is the lowest level's outline with narrow notches (a stairwell, a light well)
    closed, so it reads as one building; where it is wider than the home its top is shown.
    """
    top = lowest.elevation
    block: BaseGeometry = Polygon()
    if top > 0.05 and not outline.is_empty:
        block = outline.buffer(CONTEXT_CLOSING, join_style="mitre").buffer(
            -CONTEXT_CLOSING, join_style="mitre"
        )
        # Simplifying drops the collinear and repeated vertices the closing leaves behind.
        block = _fill_holes(block.union(outline)).simplify(1e-6)
        for polygon in polygons_of(block):
            edges = ring_edges(densify(polygon, 0.5, 3.0))
            model.surfaces.add(None, "context", side_quads(edges, 0.0, top))
        for polygon in polygons_of(block.difference(outline)):
            model.surfaces.add(None, "context", horizontal(densify(polygon), top, up=True))
        model.occluders.append(_occluder(block, 0.0, top - lowest.slab_thickness))
        model.occluders.append(_occluder(block.difference(outline), 0.0, top))
    everything = shapely.union_all([*model.outline.values(), block] + [r.shape for r in plan.rooms])
    minx, miny, maxx, maxy = everything.bounds
    margin = plan.ground_margin
    square = shapely.box(minx - margin, miny - margin, maxx + margin, maxy + margin)
    ring = block.buffer(GROUND_RING, join_style="mitre") if not block.is_empty else Polygon()
    for region in (square.difference(ring), ring.difference(block)):
        for polygon in polygons_of(region):
            model.surfaces.add(None, "ground", horizontal(densify(polygon, 0.3, 2.0), 0.0, up=True))
    model.context = block


def _occluder(shape: BaseGeometry, bottom: float, top: float) -> Prism:
    """A solid prism for AO only: plan polygon(s) (metres) from ``bottom`` to ``top`` (z, m)."""
    polygons = polygons_of(shape)
    merged = polygons[0] if len(polygons) == 1 else shapely.MultiPolygon(polygons)
    return Prism(merged, bottom, top, None, "occluder")


def _fill_holes(shape: BaseGeometry) -> BaseGeometry:
    """Drop interior rings (e.g. a light well between rooms) that are smaller than 0.5 m²."""
    polygons = []
    for polygon in polygons_of(shape):
        holes = [ring for ring in polygon.interiors if Polygon(ring).area > 0.5]
        polygons.append(Polygon(polygon.exterior, holes))
    return shapely.union_all(polygons) if polygons else Polygon()


def _parts(
    layer: BaseGeometry,
    rooms: dict[str, Polygon],
    all_rooms: BaseGeometry,
    spans: BaseGeometry | None,
) -> list[tuple[str | None, BaseGeometry]]:
    """Split a wall layer (plan metres) into the part inside each room and the part outside,
    each further split where it runs past an opening (``spans``)."""
    pieces: list[tuple[str | None, BaseGeometry]] = []
    for room_id in sorted(rooms):
        pieces.append((room_id, layer.intersection(rooms[room_id])))
    pieces.append((None, layer.difference(all_rooms)))
    parts: list[tuple[str | None, BaseGeometry]] = []
    for owner, piece in pieces:
        if piece.area <= 1e-6:
            continue
        if spans is None:
            parts.append((owner, piece))
            continue
        for split in (piece.intersection(spans), piece.difference(spans)):
            if split.area > 1e-6:
                parts.append((owner, split))
    return parts


def _wall_kind(room_id: str | None, railing: bool) -> str:
    """The surface kind of a wall part: railing, wall (facing a room) or facade (outside)."""
    if railing:
        return "railing"
    if room_id is None:
        return "facade"
    return "wall"


def _outer_edges(edges: FloatArray, layer: BaseGeometry) -> NDArray[np.bool_]:
    """Mask of edges (n, 2, 2) whose right-hand side is outside ``layer`` (a visible face)."""
    if len(edges) == 0:
        return np.zeros(0, dtype=bool)
    a, b = edges[:, 0], edges[:, 1]
    d = b - a
    length = np.linalg.norm(d, axis=1)
    keep = length > 1e-7
    right = np.column_stack([d[:, 1], -d[:, 0]]) / np.maximum(length, 1e-12)[:, None]
    probe = (a + b) / 2 + right * EDGE_PROBE
    inside = shapely.contains_xy(layer, probe[:, 0], probe[:, 1])
    return np.asarray(keep & ~inside)


def _inset_rings(polygon: Polygon) -> list[Polygon]:
    """Split a floor or ceiling (plan metres) into a border band and a core for smooth AO."""
    core = polygon.buffer(-FLOOR_INSET, join_style="mitre")
    pieces = [densify(p) for p in polygons_of(polygon.difference(core))]
    pieces += [densify(p) for p in polygons_of(core)]
    return pieces
