"""Home Assistant's websocket API, authenticated as the owner."""

from __future__ import annotations

import contextlib
import time
from collections.abc import AsyncIterator
from typing import Any

import aiohttp

from .common import REQUEST_TIMEOUT_S, DemoError
from .http_api import HomeApi


class HomeSocket:
    """Home Assistant's websocket API, authenticated as the owner."""

    def __init__(self, ws: aiohttp.ClientWebSocketResponse) -> None:
        self._ws = ws
        self._next_id = 1

    @classmethod
    @contextlib.asynccontextmanager
    async def connect(cls, api: HomeApi) -> AsyncIterator[HomeSocket]:
        """Open and authenticate a websocket connection; close it on exit."""
        if api.tokens is None:
            raise DemoError("the websocket API needs the owner's tokens; log in first")
        url = f"{api.base_url}/api/websocket"
        async with api.http.ws_connect(url, heartbeat=30) as ws:
            hello = await ws.receive_json(timeout=REQUEST_TIMEOUT_S)
            if hello.get("type") != "auth_required":
                raise DemoError(f"unexpected websocket greeting: {hello}")
            await ws.send_json({"type": "auth", "access_token": api.tokens.access_token})
            answer = await ws.receive_json(timeout=REQUEST_TIMEOUT_S)
            if answer.get("type") != "auth_ok":
                raise DemoError(f"websocket authentication failed: {answer}")
            yield cls(ws)

    async def call(self, command: str, **data: Any) -> Any:
        """Send a command and return its result; raise DemoError when it fails."""
        message_id = self._next_id
        self._next_id += 1
        await self._ws.send_json({"id": message_id, "type": command, **data})
        deadline = time.monotonic() + REQUEST_TIMEOUT_S
        while True:
            remaining = deadline - time.monotonic()
            if remaining <= 0:
                raise DemoError(f"websocket command {command!r} got no answer")
            answer = await self._ws.receive_json(timeout=remaining)
            if answer.get("id") != message_id or answer.get("type") != "result":
                continue  # an event of a subscription, or an answer to an older command
            if not answer.get("success"):
                error = answer.get("error") or {}
                raise DemoError(
                    f"websocket command {command!r} failed: "
                    f"{error.get('code', '?')}: {error.get('message', answer)}"
                )
            return answer.get("result")
