from collections.abc import Buffer

def geodesic(
    blocked: Buffer,
    nz: int,
    ny: int,
    nx: int,
    seeds: Buffer,
    seed_anchor: Buffer,
    anchors: Buffer,
    dist: Buffer,
    /,
) -> int: ...
