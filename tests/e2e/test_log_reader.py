"""Reading Home Assistant's log record by record, as the demo and the tests do."""

from __future__ import annotations

from pathlib import Path

from roomcanvas_demo import LogReader, is_untested_custom_integration_notice, roomcanvas_problems

WARNING = (
    "2026-01-05 10:00:00.123 WARNING (SyncWorker_0) [homeassistant.loader] We found a custom "
    "integration roomcanvas which has not been tested by Home Assistant."
)
ERROR = (
    "2026-01-05 10:00:01.456 ERROR (MainThread) [homeassistant.config_entries] Error setting up "
    "entry Example home for roomcanvas"
)
TRACEBACK = [
    "Traceback (most recent call last):",
    '  File "custom_components/roomcanvas/__init__.py", line 1, in async_setup_entry',
    "ValueError: no rooms",
]
INFO = "2026-01-05 10:00:02.789 INFO (MainThread) [homeassistant.core] Starting Home Assistant"


def write(path: Path, *lines: str, newline: bool = True) -> None:
    with path.open("a", encoding="utf-8") as log:
        log.write("\n".join(lines) + ("\n" if newline else ""))


def test_a_traceback_belongs_to_the_record_before_it(tmp_path: Path) -> None:
    log = tmp_path / "home-assistant.log"
    write(log, "Unable to find configuration. Creating default one", WARNING, ERROR, *TRACEBACK)
    records = LogReader(log).flush()
    assert [(record.level, record.logger) for record in records] == [
        ("WARNING", "homeassistant.loader"),
        ("ERROR", "homeassistant.config_entries"),
    ]
    assert records[1].text.endswith("ValueError: no rooms")
    assert records[1].concerns_roomcanvas
    assert records[1].at_least("ERROR")
    assert not records[0].at_least("ERROR")


def test_records_with_a_utc_offset_in_their_timestamp_are_read(tmp_path: Path) -> None:
    # Home Assistant 2026 writes the UTC offset after the time.
    log = tmp_path / "home-assistant.log"
    warning = WARNING.replace("10:00:00.123", "10:00:00.123+00:00")
    error = ERROR.replace("10:00:01.456", "10:00:01.456 +01:00")
    write(log, INFO, warning, error, *TRACEBACK)
    records = LogReader(log).flush()
    assert [(record.level, record.logger) for record in records] == [
        ("INFO", "homeassistant.core"),
        ("WARNING", "homeassistant.loader"),
        ("ERROR", "homeassistant.config_entries"),
    ]
    assert [record.text for record in roomcanvas_problems(records)] == [
        "\n".join([error, *TRACEBACK])
    ]


def test_the_last_record_waits_until_it_is_complete(tmp_path: Path) -> None:
    log = tmp_path / "home-assistant.log"
    reader = LogReader(log)
    assert reader.read_new() == []  # no file yet
    write(log, ERROR, TRACEBACK[0])
    write(log, TRACEBACK[1][:10], newline=False)  # a line still being written
    assert reader.read_new() == []
    write(log, TRACEBACK[1][10:], TRACEBACK[2], INFO)
    [error] = reader.read_new()
    assert error.text.splitlines() == [ERROR, *TRACEBACK]
    [info] = reader.flush()
    assert info.level == "INFO"
    assert not info.concerns_roomcanvas
    assert reader.flush() == []


def test_the_custom_integration_notice_is_recognised(tmp_path: Path) -> None:
    log = tmp_path / "home-assistant.log"
    write(log, WARNING, ERROR)
    notice, error = LogReader(log).flush()
    assert is_untested_custom_integration_notice(notice)
    assert not is_untested_custom_integration_notice(error)


def test_a_folder_named_after_the_project_is_not_a_concern(tmp_path: Path) -> None:
    clone = "/home/user/src/roomcanvas"
    log = tmp_path / "home-assistant.log"
    core_traceback = (
        "2026-01-05 10:00:03.000 ERROR (ImportExecutor_0) [homeassistant.components.camera] "
        "Error loading libturbojpeg\nTraceback (most recent call last):\n"
        f'  File "{clone}/.venv/lib/python3.13/site-packages/turbojpeg.py", line 1, in <module>'
    )
    ours = (
        "2026-01-05 10:00:04.000 ERROR (MainThread) [homeassistant.setup] Error during setup\n"
        "Traceback (most recent call last):\n"
        f'  File "{clone}/custom_components/roomcanvas/__init__.py", line 1, in async_setup'
    )
    write(log, core_traceback, ours)
    core, integration = LogReader(log, ignored_paths=(clone,)).flush()
    assert not core.concerns_roomcanvas
    assert integration.concerns_roomcanvas


def test_refused_logins_are_not_roomcanvas_problems(tmp_path: Path) -> None:
    log = tmp_path / "home-assistant.log"
    refused = (
        "2026-01-05 10:00:05.000 WARNING (MainThread) [homeassistant.components.http.ban] "
        "Login attempt or request with invalid authentication from localhost (127.0.0.1). "
        "Requested URL: '/api/roomcanvas/bundle/abc/model.glb'."
    )
    ours = (
        "2026-01-05 10:00:06.000 WARNING (MainThread) [custom_components.roomcanvas] "
        "Something RoomCanvas should not do"
    )
    write(log, refused, ours)
    records = LogReader(log).flush()
    assert [r.text for r in roomcanvas_problems(records)] == [ours]
