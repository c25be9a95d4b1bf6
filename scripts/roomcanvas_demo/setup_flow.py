"""Adding the RoomCanvas entry through Home Assistant's config-flow REST API, as a user would."""

from __future__ import annotations

import asyncio
import time
from collections.abc import Mapping
from typing import Any, Final

from .common import DOMAIN, ENTRY_LOAD_TIMEOUT_S, POLL_INTERVAL_S, DemoError
from .http_api import HomeApi

#: Answers to the RoomCanvas config flow, keyed by the step id the flow asks. A step the flow asks
#: that is not in the table stops the demo with a message naming it; answers to steps it does not
#: ask are unused.
type FlowAnswers = Mapping[str, Mapping[str, Any]]
#: The built-in example home, with simulated sensors (no real sensors to bind).
EXAMPLE_HOME_ANSWERS: Final[FlowAnswers] = {
    "user": {"home": "example"},
    "example": {"simulated": True},
}

#: Aborts of a config flow that mean the entry exists already (a re-run on the same folder).
_ALREADY_SET_UP: Final = frozenset({"already_configured", "single_instance_allowed"})


async def config_entries(api: HomeApi, domain: str = DOMAIN) -> list[dict[str, Any]]:
    """The config entries of ``domain``, as Home Assistant's REST API lists them."""
    entries: list[dict[str, Any]] = await api.get(
        f"/api/config/config_entries/entry?domain={domain}"
    )
    return entries


async def add_config_entry(
    api: HomeApi, answers: FlowAnswers, domain: str = DOMAIN, max_steps: int = 20
) -> dict[str, Any]:
    """Add an entry through the config-flow REST API, answering each step from ``answers``.

    Returns the entry (as the REST API shows it). A step without an answer, a step that refuses
    its answer and an abort stop with DemoError; an abort because the entry exists already (a
    re-run on the same folder) returns the existing entry.
    """
    result = await api.post("/api/config/config_entries/flow", {"handler": domain})
    answered: str | None = None
    for _ in range(max_steps):
        kind = result.get("type")
        if kind == "create_entry":
            entry: dict[str, Any] = result["result"]
            return entry
        if kind == "abort":
            reason = result.get("reason")
            existing = await config_entries(api, domain)
            if reason in _ALREADY_SET_UP and existing:
                return existing[0]
            raise DemoError(f"the {domain} config flow aborted: {reason}")
        if kind not in {"form", "menu"}:
            raise DemoError(
                f"the {domain} config flow returned a {kind!r} step, which the demo "
                f"cannot answer: {result}"
            )
        step_id = result["step_id"]
        errors = result.get("errors") or {}
        if errors and step_id == answered:
            raise DemoError(
                f"the {domain} config flow refused the answer to step {step_id!r} "
                f"{dict(answers[step_id])}: {errors} {result.get('description_placeholders') or ''}"
            )
        if step_id not in answers:
            raise DemoError(
                f"the {domain} config flow asks step {step_id!r}, which the demo has no answer "
                f"for (it answers {', '.join(sorted(answers)) or 'no step'})"
            )
        answered = step_id
        result = await api.post(
            f"/api/config/config_entries/flow/{result['flow_id']}", dict(answers[step_id])
        )
    raise DemoError(f"the {domain} config flow did not finish within {max_steps} steps")


async def wait_until_loaded(
    api: HomeApi, entry_id: str, timeout_s: float = ENTRY_LOAD_TIMEOUT_S
) -> None:
    """Wait until the entry is loaded; stop with its state and reason when it does not load."""
    deadline = time.monotonic() + timeout_s
    while True:
        entry = next((e for e in await config_entries(api) if e["entry_id"] == entry_id), None)
        if entry is None:
            raise DemoError(f"config entry {entry_id} does not exist")
        state = entry["state"]
        if state == "loaded":
            return
        if state not in {"not_loaded", "setup_in_progress", "setup_retry"} or (
            time.monotonic() > deadline
        ):
            raise DemoError(
                f"config entry {entry['title']!r} is {state}: {entry.get('reason') or 'no reason'}"
            )
        await asyncio.sleep(POLL_INTERVAL_S)
