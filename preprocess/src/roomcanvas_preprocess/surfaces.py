"""Triangle soups grouped by (room, kind), polygon triangulation and prism meshing.

Internal 3D coordinates are plan metres with z up: (x, y, z), z measured from the ground
(absolute); they are turned into glTF axes only when written (see docs/coordinates.md).
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass, field

import numpy as np
import shapely
from numpy.typing import NDArray
from shapely.geometry import MultiPolygon, Polygon
from shapely.geometry.base import BaseGeometry
from shapely.geometry.polygon import orient

type FloatArray = NDArray[np.float64]
type SurfaceKey = tuple[str | None, str]

MIN_AREA = 1e-6


@dataclass(frozen=True)
class Prism:
    """A vertical prism: plan polygon(s) (metres) extruded from ``bottom`` to ``top`` (z, m)."""

    shape: BaseGeometry
    bottom: float
    top: float
    room: str | None
    kind: str
    occludes: bool = True
    # Faces emitted by :func:`add_prism`.
    sides: bool = True
    cap_top: bool = True
    cap_bottom: bool = True


@dataclass
class SurfaceSet:
    """Triangles (n, 3, 3), plan metres z-up, collected per (room id or None, kind)."""

    parts: dict[SurfaceKey, list[FloatArray]] = field(default_factory=dict)

    def add(self, room: str | None, kind: str, triangles: FloatArray) -> None:
        """Add triangles (n, 3, 3); counter-clockwise seen from the side their normal faces."""
        if len(triangles):
            self.parts.setdefault((room, kind), []).append(np.asarray(triangles, dtype=float))

    def merged(self) -> dict[SurfaceKey, FloatArray]:
        """Return one (n, 3, 3) array per key, keys sorted, degenerate triangles dropped."""
        result: dict[SurfaceKey, FloatArray] = {}
        for key in sorted(self.parts, key=lambda k: (k[0] or "", k[1])):
            triangles = np.concatenate(self.parts[key])
            cross = np.cross(triangles[:, 1] - triangles[:, 0], triangles[:, 2] - triangles[:, 0])
            keep = np.linalg.norm(cross, axis=1) > 2 * MIN_AREA
            if keep.any():
                result[key] = triangles[keep]
        return result


def polygons_of(geometry: BaseGeometry) -> list[Polygon]:
    """The non-empty polygons (plan metres) inside any shapely geometry, oriented CCW."""
    if geometry.is_empty:
        return []
    if isinstance(geometry, Polygon):
        return [orient(geometry, 1.0)] if geometry.area > MIN_AREA else []
    if isinstance(geometry, MultiPolygon) or hasattr(geometry, "geoms"):
        found: list[Polygon] = []
        for part in geometry.geoms:
            found.extend(polygons_of(part))
        return found
    return []


def densify(polygon: Polygon, near: float = 0.25, spacing: float = 1.2) -> Polygon:
    """Insert ring vertices (plan metres) ``near`` each corner and every ``spacing`` between."""

    def ring(coords: list[tuple[float, float]]) -> list[tuple[float, float]]:
        out: list[tuple[float, float]] = []
        for a, b in itertools.pairwise(coords):
            ax, ay = a
            bx, by = b
            length = float(np.hypot(bx - ax, by - ay))
            stops: list[float] = [0.0]
            if length > 3 * near:
                inner = length - 2 * near
                count = max(1, int(np.ceil(inner / spacing)))
                stops += [near + inner * k / count for k in range(count + 1)]
            elif length > 2 * spacing:
                count = int(np.ceil(length / spacing))
                stops += [length * k / count for k in range(1, count)]
            for t in stops:
                f = t / length if length > 0 else 0.0
                out.append((ax + (bx - ax) * f, ay + (by - ay) * f))
        out.append(out[0])
        return out

    exterior = ring([(float(x), float(y)) for x, y in polygon.exterior.coords])
    holes = [ring([(float(x), float(y)) for x, y in r.coords]) for r in polygon.interiors]
    return Polygon(exterior, holes)


def triangulate(polygon: Polygon) -> FloatArray:
    """Triangles (n, 3, 2) covering a plan polygon (metres), counter-clockwise."""
    if polygon.is_empty or polygon.area <= MIN_AREA:
        return np.zeros((0, 3, 2))
    collection = _constrained_delaunay(polygon)
    coords = [np.asarray(tri.exterior.coords)[:3] for tri in collection.geoms]
    if not coords:
        return np.zeros((0, 3, 2))
    triangles = np.asarray(coords, dtype=float)
    e1 = triangles[:, 1] - triangles[:, 0]
    e2 = triangles[:, 2] - triangles[:, 0]
    signed = e1[:, 0] * e2[:, 1] - e1[:, 1] * e2[:, 0]
    flip = signed < 0
    triangles[flip] = triangles[flip][:, [0, 2, 1]]
    result: FloatArray = triangles[np.abs(signed) > 2 * MIN_AREA]
    return result


def _constrained_delaunay(polygon: Polygon) -> BaseGeometry:
    """Constrained Delaunay triangles of a plan polygon, retried on repaired copies if needed."""
    try:
        return shapely.constrained_delaunay_triangles(polygon)
    except shapely.errors.GEOSException:
        pass
    # Nearly collinear vertices from boolean operations can upset the triangulator; snapping to
    # a 0.1 mm (then 1 mm) grid removes them without visibly changing the shape. Snapping itself
    # can fail on such rings, so each copy is first made valid.
    for grid in (1e-4, 1e-3):
        try:
            snapped = shapely.set_precision(shapely.make_valid(polygon), grid)
            triangles: list[BaseGeometry] = []
            for part in polygons_of(snapped):
                if part.area > MIN_AREA:
                    triangles.extend(shapely.constrained_delaunay_triangles(part).geoms)
            return shapely.GeometryCollection(triangles)
        except shapely.errors.GEOSException:
            continue
    return _delaunay_inside(polygon)


def _delaunay_inside(polygon: Polygon) -> BaseGeometry:
    """Delaunay triangles of a polygon's vertices whose middles lie inside it (last resort)."""
    triangles = shapely.delaunay_triangles(shapely.MultiPoint(_vertices(polygon)))
    inside = [t for t in triangles.geoms if polygon.covers(t.representative_point())]
    return shapely.GeometryCollection(inside)


def _vertices(polygon: Polygon) -> list[tuple[float, float]]:
    rings = [polygon.exterior, *polygon.interiors]
    return [(float(x), float(y)) for ring in rings for x, y in ring.coords[:-1]]


def horizontal(polygon: Polygon, z: float, *, up: bool) -> FloatArray:
    """Triangles (n, 3, 3) of a plan polygon at height ``z`` (metres), facing up or down."""
    flat = triangulate(polygon)
    triangles = np.concatenate([flat, np.full((len(flat), 3, 1), z)], axis=2)
    result: FloatArray = triangles if up else triangles[:, [0, 2, 1]]
    return result


def ring_edges(polygon: Polygon) -> FloatArray:
    """Edges (n, 2, 2) of all rings of a CCW-oriented polygon; the outside is on the right."""
    edges: list[FloatArray] = []
    for ring in [polygon.exterior, *polygon.interiors]:
        coords = np.asarray(ring.coords, dtype=float)
        edges.append(np.stack([coords[:-1], coords[1:]], axis=1))
    return np.concatenate(edges) if edges else np.zeros((0, 2, 2))


def side_quads(edges: FloatArray, bottom: float, top: float) -> FloatArray:
    """Vertical quads (2n, 3, 3) over plan edges (n, 2, 2) from ``bottom`` to ``top`` (metres).

    The quads face to the right of each edge (outwards for CCW rings).
    """
    if len(edges) == 0 or top - bottom <= 1e-9:
        return np.zeros((0, 3, 3))
    a = edges[:, 0]
    b = edges[:, 1]
    n = len(edges)
    z0 = np.full((n, 1), bottom)
    z1 = np.full((n, 1), top)
    a0 = np.hstack([a, z0])
    b0 = np.hstack([b, z0])
    b1 = np.hstack([b, z1])
    a1 = np.hstack([a, z1])
    first = np.stack([a0, b0, b1], axis=1)
    second = np.stack([a0, b1, a1], axis=1)
    return np.concatenate([first, second])


def add_prism(surfaces: SurfaceSet, prism: Prism) -> None:
    """Mesh a prism's faces into ``surfaces`` (all coordinates plan metres, z up)."""
    for polygon in polygons_of(prism.shape):
        if prism.sides:
            surfaces.add(
                prism.room, prism.kind, side_quads(ring_edges(polygon), prism.bottom, prism.top)
            )
        if prism.cap_top:
            surfaces.add(prism.room, prism.kind, horizontal(polygon, prism.top, up=True))
        if prism.cap_bottom:
            surfaces.add(prism.room, prism.kind, horizontal(polygon, prism.bottom, up=False))


def box(
    origin: tuple[float, float],
    along: tuple[float, float],
    span: tuple[float, float],
    across: tuple[float, float],
) -> Polygon:
    """A plan rectangle (metres): ``span`` = (start, end) along unit ``along`` from ``origin``,
    ``across`` = (left, right) extents to either side (left = 90 degrees counter-clockwise)."""
    start, end = span
    left, right = across
    ux, uy = along
    nx, ny = -uy, ux
    ox, oy = origin
    points = [
        (ox + ux * start - nx * right, oy + uy * start - ny * right),
        (ox + ux * end - nx * right, oy + uy * end - ny * right),
        (ox + ux * end + nx * left, oy + uy * end + ny * left),
        (ox + ux * start + nx * left, oy + uy * start + ny * left),
    ]
    return orient(Polygon(points), 1.0)
