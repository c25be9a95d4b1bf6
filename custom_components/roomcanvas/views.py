"""Serving a home's bundle files to logged-in users only.

A floor plan is private: the files go through a ``HomeAssistantView`` with ``requires_auth``
(never a static path, which Home Assistant serves without authentication), and only files that
the bundle's ``bundle.json`` lists can be fetched, so no path can reach outside the bundle.
"""

from __future__ import annotations

import gzip
from http import HTTPStatus
from typing import Final

from aiohttp import web
from homeassistant.core import HomeAssistant
from homeassistant.helpers.http import KEY_HASS, HomeAssistantView

from .bundle import BundleError, contained_file
from .const import DOMAIN

BUNDLE_URL: Final = "/api/roomcanvas/bundle"
CONTENT_TYPES: Final = {
    ".glb": "model/gltf-binary",
    ".gltf": "model/gltf+json",
    ".png": "image/png",
    ".json": "application/json",
}
#: Files sent gzip-compressed to a browser that accepts it: the model (about a fifth of its size)
#: and the structure. PNGs are compressed already; Home Assistant compresses no view's answer.
COMPRESSED_SUFFIXES: Final = frozenset({".glb", ".gltf", ".json"})
#: Fast rather than smallest: the answer is compressed once per browser (it keeps the file).
GZIP_LEVEL: Final = 6


def file_url(entry_id: str, name: str, sha256: str) -> str:
    """Return the URL of a bundle file; the version parameter changes when the file does."""
    return f"{BUNDLE_URL}/{entry_id}/{name}?v={sha256[:16]}"


class BundleFileView(HomeAssistantView):
    """``GET /api/roomcanvas/bundle/{entry_id}/{name}``: one listed file of an entry's bundle."""

    url = BUNDLE_URL + "/{entry_id}/{name:.+}"
    name = "api:roomcanvas:bundle"
    requires_auth = True

    async def get(self, request: web.Request, entry_id: str, name: str) -> web.StreamResponse:
        """Answer with the file, 304 when the browser has it, 404 for anything not listed."""
        hass: HomeAssistant = request.app[KEY_HASS]
        entry = hass.config_entries.async_get_entry(entry_id)
        if entry is None or entry.domain != DOMAIN or not hasattr(entry, "runtime_data"):
            return web.Response(status=HTTPStatus.NOT_FOUND, text="No such RoomCanvas home")
        bundle = entry.runtime_data.bundle
        listed = bundle.files.get(name)
        if listed is None:
            return web.Response(status=HTTPStatus.NOT_FOUND, text="Not a file of this bundle")
        suffix = name[name.rfind(".") :].lower() if "." in name else ""
        compressed = suffix in COMPRESSED_SUFFIXES and accepts_gzip(request)
        # Each encoding is a representation of its own, with a tag of its own.
        etag = f'"{listed["sha256"]}{"-gzip" if compressed else ""}"'
        versioned = request.query.get("v") == listed["sha256"][:16]
        headers = {
            "ETag": etag,
            "Vary": "Accept-Encoding",
            # Private: a floor plan must never sit in a shared cache. A versioned URL never
            # changes its content, so the browser may keep it; otherwise it asks each time.
            "Cache-Control": "private, max-age=31536000, immutable"
            if versioned
            else "private, no-cache",
        }
        if etag in request.headers.get("If-None-Match", ""):
            return web.Response(status=HTTPStatus.NOT_MODIFIED, headers=headers)
        headers["Content-Type"] = CONTENT_TYPES.get(suffix, "application/octet-stream")
        if compressed:
            headers["Content-Encoding"] = "gzip"

        def read() -> bytes:
            # Checked again at every serve: the folder may have changed since set-up.
            body = contained_file(bundle.directory, name).read_bytes()
            return gzip.compress(body, GZIP_LEVEL, mtime=0) if compressed else body

        try:
            body = await hass.async_add_executor_job(read)
        except BundleError:
            return web.Response(
                status=HTTPStatus.NOT_FOUND, text=f"{name} is not a plain file of this bundle"
            )
        except OSError:
            return web.Response(status=HTTPStatus.NOT_FOUND, text="The bundle file is gone")
        return web.Response(body=body, headers=headers)


def accepts_gzip(request: web.Request) -> bool:
    """Whether the request's ``Accept-Encoding`` takes gzip: named, or ``*``, with a quality
    above 0 (RFC 9110, 12.5.3)."""
    qualities: dict[str, float] = {}
    for part in request.headers.get("Accept-Encoding", "").lower().split(","):
        coding, *params = (piece.strip() for piece in part.split(";"))
        quality = 1.0
        for param in params:
            if param.startswith("q="):
                try:
                    quality = float(param[2:])
                except ValueError:
                    quality = 0.0
        if coding:
            qualities[coding] = quality
    return qualities.get("gzip", qualities.get("*", 0.0)) > 0
