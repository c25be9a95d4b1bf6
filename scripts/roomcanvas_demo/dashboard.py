"""The demo dashboard: the RoomCanvas card and a history graph of room means, saved through the
Lovelace websocket API.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any, Final

from .socket_api import HomeSocket

#: Where the integration serves the card's entry module (without its version query).
CARD_RESOURCE_PATH: Final = "/roomcanvas_static/roomcanvas-card.js"
CARD_TYPE: Final = "custom:roomcanvas-card"

#: Lovelace requires a hyphen in the URL path of a dashboard.
DASHBOARD_URL_PATH: Final = "roomcanvas-demo"
DASHBOARD_TITLE: Final = "RoomCanvas"
#: The dashboard's history graph shows this many rooms' mean temperatures: the entry's entities
#: with the translation key below, in the order the integration registered them. While the entry
#: has none, the dashboard has no history graph (a graph of missing entities shows an error).
HISTORY_GRAPH_ROOMS: Final = 2
ROOM_MEAN_TRANSLATION_KEY: Final = "mean_temperature"


async def room_mean_entities(
    socket_api: HomeSocket, entry_id: str, count: int = HISTORY_GRAPH_ROOMS
) -> list[str]:
    """The entity ids of the first ``count`` room mean temperatures of the entry."""
    registry = await socket_api.call("config/entity_registry/list")
    return [
        entity["entity_id"]
        for entity in registry
        if entity.get("config_entry_id") == entry_id
        and entity.get("translation_key") == ROOM_MEAN_TRANSLATION_KEY
    ][:count]


def dashboard_config(entry_id: str, history_entities: Sequence[str] = ()) -> dict[str, Any]:
    """The demo dashboard: the RoomCanvas card first, then a history graph of the room means."""
    cards: list[dict[str, Any]] = [{"type": CARD_TYPE, "entry": entry_id}]
    if history_entities:
        cards.append(
            {
                "type": "history-graph",
                "title": "Room temperatures",
                "hours_to_show": 24,
                "entities": list(history_entities),
            }
        )
    return {
        "title": DASHBOARD_TITLE,
        "views": [
            {
                "title": "Home",
                "path": "home",
                "type": "sections",
                "max_columns": 1,
                "sections": [{"type": "grid", "cards": cards}],
            }
        ],
    }


async def ensure_dashboard(
    socket_api: HomeSocket, url_path: str, config: Mapping[str, Any]
) -> None:
    """Create the dashboard (unless it exists) and save ``config`` as its configuration."""
    dashboards = await socket_api.call("lovelace/dashboards/list")
    if not any(dashboard.get("url_path") == url_path for dashboard in dashboards):
        await socket_api.call(
            "lovelace/dashboards/create",
            url_path=url_path,
            title=str(config.get("title", url_path)),
            icon="mdi:floor-plan",
            show_in_sidebar=True,
            require_admin=False,
        )
    await socket_api.call("lovelace/config/save", url_path=url_path, config=dict(config))


def dashboard_cards(view: Mapping[str, Any]) -> list[dict[str, Any]]:
    """The cards of a dashboard view, in masonry views and in the sections of sections views."""
    cards: list[dict[str, Any]] = list(view.get("cards", []))
    for section in view.get("sections", []):
        cards.extend(section.get("cards", []))
    return cards
