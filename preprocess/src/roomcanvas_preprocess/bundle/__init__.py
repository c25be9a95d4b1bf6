"""Building a bundle from a plan and writing it (see docs/bundle-format.md).

``check`` checks a plan for a build, ``build`` runs the steps in memory, ``meshes`` and
``structure`` make the glTF files' contents, ``distances`` the distance atlases, ``manifest``
bundle.json, ``write`` puts the files in a folder.
"""

from .build import BuildResult, build
from .check import OUTSIDE_FIELD, Checked, check_plan
from .distances import FIELD_THREADS, DistanceVolumes, ProgressFn, distance_volumes
from .manifest import (
    BUNDLE_FILE,
    BUNDLE_FORMAT,
    BUNDLE_VERSION,
    MODEL_FILE,
    STRUCTURE_FILE,
    bundle_document,
)
from .meshes import room_volume_triangles
from .write import write_bundle

__all__ = [
    "BUNDLE_FILE",
    "BUNDLE_FORMAT",
    "BUNDLE_VERSION",
    "FIELD_THREADS",
    "MODEL_FILE",
    "OUTSIDE_FIELD",
    "STRUCTURE_FILE",
    "BuildResult",
    "Checked",
    "DistanceVolumes",
    "ProgressFn",
    "build",
    "bundle_document",
    "check_plan",
    "distance_volumes",
    "room_volume_triangles",
    "write_bundle",
]
