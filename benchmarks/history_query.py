"""Benchmark of the history query engine on a year of hourly statistics for 10 sensors.

Starts a minimal Home Assistant core with the recorder on an SQLite file in a temporary folder,
imports a year of generated hourly statistics (mean, min, max) for 10 sensors and times
``async_query_series`` end to end (database read on the recorder's executor plus bucketing):

    (a) a year at hourly resolution for the 10 sensors;
    (b) the daily mean around noon (11:00-13:00 local) for every March of the last five years
        (the data holds one year, so one March).

Each line gives the median (and range) of the wall-clock times of several runs after a warm-up
run, and the median CPU time of the process, which depends less on other work on the machine.
Run from the repository root:

    .venv/bin/python benchmarks/history_query.py [--runs N]
"""

from __future__ import annotations

import argparse
import asyncio
import logging
import math
import statistics as stats
import sys
import tempfile
import time as wall
from datetime import UTC, datetime, time, timedelta
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from homeassistant import config_entries, loader
from homeassistant.components.recorder.db_schema import Statistics
from homeassistant.components.recorder.models import (
    StatisticData,
    StatisticMeanType,
    StatisticMetaData,
)
from homeassistant.components.recorder.statistics import (
    StatisticsRow,
    async_import_statistics,
    get_metadata,
    statistics_during_period,
)
from homeassistant.components.recorder.util import session_scope
from homeassistant.core import HomeAssistant
from homeassistant.helpers import entity_registry as er
from homeassistant.helpers.recorder import (
    async_initialize_recorder,
    get_instance,
)
from homeassistant.setup import async_setup_component
from sqlalchemy import insert

from custom_components.roomcanvas.history.query import SeriesRequest, TimeOfDayWindow
from custom_components.roomcanvas.history.recorder import async_query_series

TIME_ZONE = "Europe/Berlin"
SENSORS = [f"sensor.room_{i}_temperature" for i in range(10)]
HOURS = 365 * 24


def generated_rows(index: int, start: datetime) -> list[StatisticData]:
    """A year of hourly statistics: a daily and a yearly cycle, different per sensor."""
    rows: list[StatisticData] = []
    for hour in range(HOURS):
        moment = start + timedelta(hours=hour)
        mean = (
            20
            + index / 2
            + 2 * math.sin(hour / 24 * 2 * math.pi)
            + 4 * math.sin(hour / HOURS * 2 * math.pi)
        )
        rows.append({"start": moment, "mean": mean, "min": mean - 0.4, "max": mean + 0.6})
    return rows


async def import_year(hass: HomeAssistant, start: datetime) -> None:
    """Import the year: the first hour through the recorder's import, the rest in bulk.

    The recorder's import checks each row for an existing one (a query per row, minutes for
    87,600 rows); the bulk insert writes the same rows into the same table in seconds.
    """
    instance = get_instance(hass)
    for entity_id in SENSORS:
        metadata: StatisticMetaData = {
            "mean_type": StatisticMeanType.ARITHMETIC,
            "has_sum": False,
            "name": None,
            "source": "recorder",
            "statistic_id": entity_id,
            "unit_of_measurement": "°C",
        }
        async_import_statistics(hass, metadata, generated_rows(SENSORS.index(entity_id), start)[:1])
    await hass.async_block_till_done()
    await instance.async_block_till_done()

    def bulk_insert() -> None:
        ids = {
            key: value[0] for key, value in get_metadata(hass, statistic_ids=set(SENSORS)).items()
        }
        created = wall.time()
        with session_scope(session=instance.get_session()) as session:
            for index, entity_id in enumerate(SENSORS):
                session.execute(
                    insert(Statistics),
                    [
                        {
                            "metadata_id": ids[entity_id],
                            "created_ts": created,
                            "start_ts": row["start"].timestamp(),
                            "mean": row["mean"],
                            "min": row["min"],
                            "max": row["max"],
                        }
                        for row in generated_rows(index, start)[1:]
                    ],
                )

    await instance.async_add_executor_job(bulk_insert)


async def timed(
    hass: HomeAssistant, request: SeriesRequest, runs: int
) -> tuple[list[float], list[float], int]:
    """Wall-clock and CPU milliseconds of each run, and the number of points answered."""
    await async_query_series(hass, SENSORS, request)  # warm-up
    times, cpu_times, points = [], [], 0
    for _ in range(runs):
        began, began_cpu = wall.perf_counter(), wall.process_time()
        answer = await async_query_series(hass, SENSORS, request)
        times.append((wall.perf_counter() - began) * 1000)
        cpu_times.append((wall.process_time() - began_cpu) * 1000)
        points = sum(len(series["value"]) for series in answer.values())
    return times, cpu_times, points


async def timed_recorder_read(
    hass: HomeAssistant, start: datetime, end: datetime, runs: int
) -> tuple[list[float], list[float], int]:
    """The same as ``timed`` for the bare recorder read that (a) is built on."""

    def read() -> dict[str, list[StatisticsRow]]:
        return statistics_during_period(
            hass,
            start_time=start,
            end_time=end,
            statistic_ids=set(SENSORS),
            period="hour",
            units=None,
            types={"mean"},
        )

    instance = get_instance(hass)
    await instance.async_add_executor_job(read)
    times, cpu_times, rows = [], [], 0
    for _ in range(runs):
        began, began_cpu = wall.perf_counter(), wall.process_time()
        found = await instance.async_add_executor_job(read)
        times.append((wall.perf_counter() - began) * 1000)
        cpu_times.append((wall.process_time() - began_cpu) * 1000)
        rows = sum(len(entity_rows) for entity_rows in found.values())
    return times, cpu_times, rows


def report(
    label: str, times: list[float], cpu_times: list[float], count: int, noun: str = "points"
) -> None:
    print(
        f"{label}: median {stats.median(times):.1f} ms "
        f"(min {min(times):.1f}, max {max(times):.1f}; CPU median {stats.median(cpu_times):.1f} ms;"
        f" {len(times)} runs; {count} {noun})"
    )


async def start_core(config_dir: str) -> HomeAssistant:
    """A Home Assistant core with just the recorder, on an SQLite file in ``config_dir``."""
    hass = HomeAssistant(config_dir)
    loader.async_setup(hass)
    async_initialize_recorder(hass)
    await hass.config.async_set_time_zone(TIME_ZONE)
    hass.config_entries = config_entries.ConfigEntries(hass, {})
    await hass.config_entries.async_initialize()
    await er.async_load(hass)
    db_url = f"sqlite:///{Path(config_dir) / 'home-assistant_v2.db'}"
    if not await async_setup_component(hass, "recorder", {"recorder": {"db_url": db_url}}):
        raise RuntimeError("the recorder did not start")
    await hass.async_start()
    return hass


async def main(runs: int) -> None:
    logging.basicConfig(level=logging.ERROR)
    with tempfile.TemporaryDirectory() as config_dir:
        hass = await start_core(config_dir)
        try:
            await run_queries(hass, runs)
        finally:
            await hass.async_stop(force=True)


async def run_queries(hass: HomeAssistant, runs: int) -> None:
    now = datetime.now(UTC).replace(minute=0, second=0, microsecond=0)
    first_hour = now - timedelta(hours=HOURS)
    began = wall.perf_counter()
    await import_year(hass, first_hour)
    print(
        f"imported {len(SENSORS)} sensors x {HOURS} hourly rows into SQLite "
        f"in {wall.perf_counter() - began:.1f} s"
    )
    year = SeriesRequest(start=first_hour, end=now, resolution="hour", time_zone=TIME_ZONE)
    report("(a) a year at hourly resolution, 10 sensors", *await timed(hass, year, runs))
    report(
        "    for comparison, the recorder's statistics_during_period alone for (a)'s rows",
        *await timed_recorder_read(hass, first_hour, now, runs),
        noun="rows",
    )
    noon_in_march = SeriesRequest(
        start=now.replace(year=now.year - 5),
        end=now,
        resolution="day",
        aggregate="mean",
        time_of_day=TimeOfDayWindow(after=time(11), before=time(13)),
        months=frozenset({3}),
        time_zone=TIME_ZONE,
    )
    report(
        "(b) daily mean 11:00-13:00 local, every March of the last 5 years, 10 sensors",
        *await timed(hass, noon_in_march, runs),
    )


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=7, help="timed runs per query (default 7)")
    asyncio.run(main(parser.parse_args().runs))
