"""Onboarding the owner account without a browser, logging in again on a folder set up before,
and waiting until Home Assistant has finished starting.
"""

from __future__ import annotations

import asyncio
import time
from typing import Final

from .common import BOOT_TIMEOUT_S, POLL_INTERVAL_S, DemoError
from .http_api import HomeApi, Owner, Tokens
from .socket_api import HomeSocket

#: reach for the internet (weather, radio stations, text to speech) and log errors without it.
ONBOARDING_NETWORK_INTEGRATIONS: Final = frozenset(
    {"google_translate", "met", "radio_browser", "shopping_list"}
)

#: Home Assistant's onboarding store (``.storage/onboarding``). The ``core_config`` step is marked
#: done before the first start, so it is never posted and ONBOARDING_NETWORK_INTEGRATIONS are never
#: set up. The location it would ask for is in configuration.yaml already.
ONBOARDING_STORE: Final = {
    "version": 4,
    "minor_version": 1,
    "key": "onboarding",
    "data": {"done": ["core_config"]},
}


async def onboard(api: HomeApi, owner: Owner) -> Tokens:
    """Create the owner account and finish onboarding without a browser; return the tokens."""
    steps = await api.get("/api/onboarding", authenticated=False)
    done = {step["step"] for step in steps if step["done"]}
    if "user" in done:
        raise DemoError("this Home Assistant has an owner already; log in instead of onboarding")
    answer = await api.post(
        "/api/onboarding/users",
        {
            "client_id": api.client_id,
            "name": owner.name,
            "username": owner.username,
            "password": owner.password,
            "language": owner.language,
        },
        authenticated=False,
    )
    tokens = await api.fetch_tokens(answer["auth_code"])
    # "core_config" is marked done in the store before the first start (see ONBOARDING_STORE).
    if "analytics" not in done:
        await api.post("/api/onboarding/analytics")
    if "integration" not in done:
        await api.post(
            "/api/onboarding/integration",
            {"client_id": api.client_id, "redirect_uri": f"{api.client_id}?auth_callback=1"},
        )
    steps = await api.get("/api/onboarding", authenticated=False)
    missing = [step["step"] for step in steps if not step["done"]]
    if missing:
        raise DemoError(f"onboarding is not finished; open steps: {', '.join(missing)}")
    return tokens


async def log_in(api: HomeApi, owner: Owner) -> Tokens:
    """Log the owner in through Home Assistant's login flow; return the tokens."""
    flow = await api.post(
        "/auth/login_flow",
        {
            "client_id": api.client_id,
            "handler": ["homeassistant", None],
            "redirect_uri": api.client_id,
        },
        authenticated=False,
    )
    result = await api.post(
        f"/auth/login_flow/{flow['flow_id']}",
        {"client_id": api.client_id, "username": owner.username, "password": owner.password},
        authenticated=False,
    )
    if result.get("type") != "create_entry":
        raise DemoError(f"logging in as {owner.username!r} failed: {result.get('errors', result)}")
    return await api.fetch_tokens(result["result"])


async def is_onboarded(api: HomeApi) -> bool:
    """Whether an owner account exists already (a folder that was set up before)."""
    answer = await api.request("GET", "/api/onboarding", expect=(200, 404), authenticated=False)
    if not isinstance(answer, list):
        return True  # the onboarding views are gone once onboarding is complete
    return any(step["step"] == "user" and step["done"] for step in answer)


async def wait_until_running(socket_api: HomeSocket, timeout_s: float = BOOT_TIMEOUT_S) -> None:
    """Wait until Home Assistant has finished starting (its state is RUNNING)."""
    deadline = time.monotonic() + timeout_s
    while True:
        config = await socket_api.call("get_config")
        if config.get("state") == "RUNNING":
            return
        if time.monotonic() > deadline:
            raise DemoError(f"Home Assistant is still {config.get('state')} after {timeout_s} s")
        await asyncio.sleep(POLL_INTERVAL_S)
