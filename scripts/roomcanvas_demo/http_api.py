"""Home Assistant's REST API as the demo's owner account: the account, its tokens and the client."""

from __future__ import annotations

import json
import os
import secrets
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Final, Self

import aiohttp

from .common import DemoError
from .server import REAL_CLOCK, ServerClock

#: Written into the configuration folder so a later run on the same folder can log in again.
OWNER_FILE: Final = "roomcanvas-demo-owner.json"


@dataclass(frozen=True)
class Owner:
    """The owner account the demo creates (or logs in with, on a folder set up before)."""

    name: str
    username: str
    password: str
    language: str = "en"

    @classmethod
    def generated(cls) -> Self:
        """An owner with a fresh random password."""
        return cls(name="Demo Owner", username="demo", password=secrets.token_urlsafe(12))

    def save(self, config_dir: Path) -> None:
        """Keep the credentials in the configuration folder (readable by its owner only)."""
        path = config_dir / OWNER_FILE
        path.unlink(missing_ok=True)
        descriptor = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o600)
        with os.fdopen(descriptor, "w", encoding="utf-8") as file:
            json.dump(
                {"name": self.name, "username": self.username, "password": self.password}, file
            )

    @classmethod
    def load(cls, config_dir: Path) -> Self | None:
        """The credentials a previous run saved in ``config_dir``, if any."""
        path = config_dir / OWNER_FILE
        if not path.is_file():
            return None
        data = json.loads(path.read_text("utf-8"))
        return cls(name=data["name"], username=data["username"], password=data["password"])


@dataclass(frozen=True)
class Tokens:
    """An owner's tokens, as ``/auth/token`` returned them."""

    access_token: str
    refresh_token: str
    token_type: str
    expires_in: int
    client_id: str
    issued_at: float

    def browser_storage(self, base_url: str) -> dict[str, Any]:
        """The ``hassTokens`` entry of the frontend's localStorage that logs a browser in."""
        return {
            "access_token": self.access_token,
            "token_type": self.token_type,
            "refresh_token": self.refresh_token,
            "expires_in": self.expires_in,
            "hassUrl": base_url,
            "clientId": self.client_id,
            "expires": int((self.issued_at + self.expires_in) * 1000),
        }


class HomeApi:
    """Home Assistant's REST API at ``base_url``, as the owner (once ``tokens`` is set)."""

    def __init__(
        self, http: aiohttp.ClientSession, base_url: str, clock: ServerClock = REAL_CLOCK
    ) -> None:
        self.http = http
        self.base_url = base_url
        self.clock = clock
        self.tokens: Tokens | None = None

    @property
    def client_id(self) -> str:
        """The OAuth client id of the demo: the server's own address, as the frontend uses."""
        return f"{self.base_url}/"

    def _headers(self) -> dict[str, str]:
        if self.tokens is None:
            return {}
        return {"Authorization": f"Bearer {self.tokens.access_token}"}

    async def request(
        self,
        method: str,
        path: str,
        *,
        json_body: Any = None,
        form: Mapping[str, str] | None = None,
        expect: Sequence[int] = (200, 201),
        authenticated: bool = True,
    ) -> Any:
        """Send a request; return the decoded JSON answer, or raise DemoError with the body."""
        headers = self._headers() if authenticated else {}
        async with self.http.request(
            method,
            f"{self.base_url}{path}",
            json=json_body,
            data=dict(form) if form is not None else None,
            headers=headers,
            allow_redirects=False,
        ) as response:
            body = await response.text()
            if response.status not in expect:
                raise DemoError(f"{method} {path} answered {response.status}: {body[:500]}")
            if not body:
                return None
            try:
                return json.loads(body)
            except json.JSONDecodeError:
                return body

    async def get(self, path: str, **kwargs: Any) -> Any:
        """GET ``path``; see ``request``."""
        return await self.request("GET", path, **kwargs)

    async def post(self, path: str, json_body: Any = None, **kwargs: Any) -> Any:
        """POST ``json_body`` to ``path``; see ``request``."""
        return await self.request("POST", path, json_body=json_body, **kwargs)

    async def fetch_tokens(self, code: str) -> Tokens:
        """Exchange an authorization code for tokens, and use them from now on."""
        issued_at = self.clock.now()
        answer = await self.request(
            "POST",
            "/auth/token",
            form={"grant_type": "authorization_code", "code": code, "client_id": self.client_id},
            authenticated=False,
        )
        self.tokens = Tokens(
            access_token=answer["access_token"],
            refresh_token=answer["refresh_token"],
            token_type=answer["token_type"],
            expires_in=int(answer["expires_in"]),
            client_id=self.client_id,
            issued_at=issued_at,
        )
        return self.tokens
