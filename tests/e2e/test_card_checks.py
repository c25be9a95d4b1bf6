"""The end-to-end checks' own rules, on inputs of their own (no server, no browser)."""

from __future__ import annotations

from .card_checks import is_frontend_error_report_source


def test_only_the_frontends_own_sources_are_excused() -> None:
    frontend = "https://raw.githubusercontent.com/home-assistant/frontend/20250411.0/src/"
    assert is_frontend_error_report_source(frontend + "state/themes-mixin.ts")
    # Anything else beyond Home Assistant still counts: another repository, another host, the
    # frontend's own files outside its sources, plain HTTP.
    assert not is_frontend_error_report_source(
        "https://raw.githubusercontent.com/someone/roomcanvas-plans/main/src/plan.yaml"
    )
    assert not is_frontend_error_report_source(
        "https://example.com/home-assistant/frontend/20250411.0/src/x.ts"
    )
    assert not is_frontend_error_report_source(
        "https://raw.githubusercontent.com/home-assistant/frontend/20250411.0/package.json"
    )
    assert not is_frontend_error_report_source(frontend.replace("https", "http") + "x.ts")
