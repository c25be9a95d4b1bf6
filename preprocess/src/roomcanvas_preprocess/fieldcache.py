"""On-disk cache of distance fields, so that changing one sensor recomputes only its field.

A field's key hashes the occupancy grid (its bytes, shape, voxel size and origin), the source
(a sensor position, or the bytes of an openings mask for the outside field) and the algorithm
version, so a stale field can never be returned: any change to what the field depends on is a
different key. Entries are ``<key>.npy`` files, written atomically (temporary file + rename).
"""

from __future__ import annotations

import hashlib
import os
import tempfile
from collections.abc import Callable, Mapping
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from .distance import ALGORITHM_VERSION, Point, geodesic_distance_field


def grid_digest(
    blocked: NDArray[np.bool_], voxel_size: float, origin: Point = (0.0, 0.0, 0.0)
) -> str:
    """Hash of an occupancy grid blocked[z, y, x] with its voxel size and origin (metres)."""
    h = hashlib.sha256()
    h.update(repr((tuple(blocked.shape), float(voxel_size), tuple(map(float, origin)))).encode())
    h.update(np.packbits(np.ascontiguousarray(blocked, dtype=np.bool_)).tobytes())
    return h.hexdigest()


def field_key(grid: str, source: Point | NDArray[np.bool_]) -> str:
    """Cache key of a field on grid ``grid_digest(...)`` from a source point (x, y, z metres)
    or an openings mask [z, y, x] (the outside field)."""
    h = hashlib.sha256()
    h.update(ALGORITHM_VERSION.encode())
    h.update(grid.encode())
    if isinstance(source, np.ndarray):
        h.update(b"mask")
        h.update(np.packbits(np.ascontiguousarray(source, dtype=np.bool_)).tobytes())
    else:
        h.update(b"point")
        h.update(repr(tuple(float(c) for c in source)).encode())
    return h.hexdigest()


class FieldCache:
    """Distance fields (float32 arrays) stored as ``.npy`` files in one directory."""

    def __init__(self, directory: str | os.PathLike[str]) -> None:
        """Use (and create when missing) ``directory``."""
        self.directory = Path(directory)
        self.directory.mkdir(parents=True, exist_ok=True)

    def _path(self, key: str) -> Path:
        if not key or not all(c in "0123456789abcdef" for c in key):
            raise ValueError("cache keys are lowercase hex digests")
        return self.directory / f"{key}.npy"

    def get(self, key: str) -> NDArray[np.float32] | None:
        """The field stored under ``key``, or None (also for an unreadable entry)."""
        path = self._path(key)
        try:
            field = np.load(path, allow_pickle=False)
        except (OSError, ValueError):
            return None
        return field if field.dtype == np.float32 else None

    def put(self, key: str, field: NDArray[np.float32]) -> None:
        """Store ``field`` under ``key`` (replacing any earlier entry)."""
        path = self._path(key)
        fd, tmp = tempfile.mkstemp(dir=self.directory, suffix=".tmp")
        try:
            with os.fdopen(fd, "wb") as f:
                np.save(f, np.asarray(field, dtype=np.float32), allow_pickle=False)
            os.replace(tmp, path)
        except BaseException:
            Path(tmp).unlink(missing_ok=True)
            raise

    def get_or_compute(
        self, key: str, compute: Callable[[], NDArray[np.float32]]
    ) -> NDArray[np.float32]:
        """The cached field, or ``compute()``'s result, stored for next time."""
        field = self.get(key)
        if field is None:
            field = compute()
            self.put(key, field)
        return field


def sensor_fields(
    blocked: NDArray[np.bool_],
    voxel_size: float,
    sources: Mapping[str, Point],
    origin: Point = (0.0, 0.0, 0.0),
    *,
    cache: FieldCache | None = None,
    max_workers: int | None = None,
) -> dict[str, NDArray[np.float32]]:
    """Geodesic fields (metres) on blocked[z, y, x] for sensors id -> (x, y, z) metres.

    Fields come from ``cache`` when it has them and are stored there otherwise. Missing fields
    are computed in threads (the kernel releases the GIL); each needs about 13 bytes per voxel
    while it runs, so ``max_workers`` bounds the memory (default: the number of CPUs).
    """
    grid = grid_digest(blocked, voxel_size, origin) if cache is not None else ""

    def one(source: Point) -> NDArray[np.float32]:
        def compute() -> NDArray[np.float32]:
            return geodesic_distance_field(blocked, voxel_size, source, origin)

        if cache is None:
            return compute()
        return cache.get_or_compute(field_key(grid, source), compute)

    with ThreadPoolExecutor(max_workers=max_workers) as pool:
        results = {sensor: pool.submit(one, source) for sensor, source in sources.items()}
        return {sensor: future.result() for sensor, future in results.items()}
