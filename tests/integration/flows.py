"""Helpers of the config and options flow tests."""

from __future__ import annotations

from typing import Any

from homeassistant.core import HomeAssistant
from homeassistant.data_entry_flow import FlowResultType


async def walk_sensor_steps(
    hass: HomeAssistant, result: Any, answers: dict[str, dict[str, str]], options: bool = False
) -> tuple[Any, list[dict[str, Any]]]:
    """Answer every sensor step (by sensor id), returning the next result and the steps seen."""
    seen: list[dict[str, Any]] = []
    while result["type"] is FlowResultType.FORM and result["step_id"] == "sensor":
        sensor = result["description_placeholders"]["sensor_id"]
        suggested = {
            str(key): key.description["suggested_value"]
            for key in result["data_schema"].schema
            if key.description and key.description.get("suggested_value")
        }
        excluded = {
            str(key): list(selector.config.get("exclude_entities", []))
            for key, selector in result["data_schema"].schema.items()
        }
        seen.append(
            {
                **result["description_placeholders"],
                "sensor": sensor,
                "suggested": suggested,
                "excluded": excluded,
            }
        )
        manager = hass.config_entries.options if options else hass.config_entries.flow
        result = await manager.async_configure(result["flow_id"], answers.get(sensor, {}))
    return result, seen
