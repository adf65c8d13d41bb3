"""The demo's report (auv-fmu-gym report): its statistics are the runtime's, its page is complete and
self-contained, and a real browser (Debian's Chromium, driven by Playwright) opens it without an error and shows it.
"""

from __future__ import annotations

import base64
import io
import os
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from auv_fmu_gym import suite
from auv_fmu_gym.report import flights, tables
from auv_fmu_gym.report.page import Figure, Table

# make py-test names the browser it installed (make chromium), so that a missing one fails there instead of skipping
CHROMIUM = os.environ.get("AUV_CHROMIUM") or "/usr/bin/chromium"
REQUIRED = bool(os.environ.get("AUV_CHROMIUM"))
FIGURES = ("fig-test-path", "fig-scenes", "fig-sonar")
TABLES = ("summary", "controllers", "test-path-flights", "scene-flights", *(f"detail-{s.key}" for s in flights.SAMPLES))


@pytest.fixture(scope="module")
def report(tmp_path_factory, fmu_path):
    """`auv-fmu-gym report` as a user runs it, once for the module: the page's path and what the command printed."""
    out = tmp_path_factory.mktemp("report")
    command = [sys.executable, "-m", "auv_fmu_gym.cli", "report", "--out", str(out), "--fmu", fmu_path, "--quiet"]
    done = subprocess.run(command, capture_output=True, text=True, check=True)
    return out / "index.html", done.stdout


def test_one_condition_pooled_is_the_runtimes_own_statistics(fmu_path):
    """Pooling relabels rows and hands them back to `auv-policy-run stats`: for a sample of one condition it must give
    exactly the figures the runtime's suite run gave that condition (means and intervals)."""
    sample = flights.Sample(
        "one", "One condition", "standard", ("random-calm",), 4, ("pid", "pid-tuned"), ("rms_e",), "pid"
    )
    document = flights.fly_sample(sample, Path(fmu_path), threads=2)
    together = tables.pooled(document, sample)
    for stat in document["statistics"]:
        mine = together[stat["controller"]]
        assert mine["scenarios"] == stat["scenarios"] == 4
        for metric in ("rms_e", "rms_h", "max_e"):
            assert mine["metrics"][metric] == stat["metrics"][metric], (stat["controller"], metric)


def test_pooled_mean_is_the_mean_over_every_condition(fmu_path):
    sample = flights.Sample(
        "two", "Two", "standard", ("random-calm", "random-constant-0.5"), 3, ("pid",), ("rms_e",), "pid"
    )
    document = flights.fly_sample(sample, Path(fmu_path), threads=2)
    rms = [r["rms_e"] for r in document["rows"]]
    assert len(rms) == 6
    stat = tables.pooled(document, sample)["pid"]["metrics"]["rms_e"]
    assert stat["mean"] == pytest.approx(np.mean(rms), rel=1e-12)
    assert stat["ci_low"] < stat["mean"] < stat["ci_high"]


def test_cells_show_percent_intervals_and_gaps():
    stat = {"metrics": {"success": {"mean": 0.9375, "ci_low": 0.84, "ci_high": 1.0}, "rms_e": {"mean": None}}}
    assert tables.cell(stat, "success") == "94% [84, 100]"
    assert tables.cell(stat, "rms_e") == "-"
    assert tables.cell(None, "rms_h") == "-"
    stat = {"metrics": {"rms_h": {"mean": 0.2049, "ci_low": 0.1701, "ci_high": 0.25}}}
    assert tables.cell(stat, "rms_h") == "0.20 [0.17, 0.25]"


def test_table_and_figure_markup_escape_and_embed():
    table = Table("t", "a <caption>", ["name", "value"], [["<b>", "1.00 [0.90, 1.10]"]], folded=True)
    markup = table.html()
    assert "<b>" not in markup.replace("<summary>", "") and "&lt;b&gt;" in markup
    assert '<td class="number">1.00 [0.90, 1.10]</td>' in markup
    assert markup.startswith("<details>")
    png = b"\x89PNG\r\n\x1a\n" + b"0" * 10
    assert base64.b64encode(png).decode() in Figure("f", "x: y", png).html()


def test_the_sonar_flight_sees_the_wall_and_keeps_clear(fmu_path):
    """The classical rule at the vertical wall, flown through FMPy: the sonar reads the wall (closeness up to near 1
    in some ray), never a reading outside [0, 1], and the vehicle never touches a sphere."""
    sonar = flights.fly_sonar(Path(fmu_path))
    assert sonar.grids.shape[1:] == (15, 15) and len(sonar.grids) == len(sonar.track) > 100
    assert 0.0 <= sonar.grids.min() and sonar.grids.max() <= 1.0
    assert sonar.grids.max() > 0.5
    assert sonar.clearance.min() > 0.0
    assert len(sonar.spheres) > 0


def test_the_page_is_complete_and_self_contained(report):
    path, _ = report
    text = path.read_text()
    for name in (*FIGURES, *TABLES):
        assert f'id="{name}"' in text, name
    # nothing fetched: no script, no stylesheet or image from elsewhere
    assert "<script" not in text and "<link" not in text
    assert not re.search(r'(src|href)="(?!data:)', text)
    assert text.count('src="data:image/png;base64,') == len(FIGURES)
    for controller in flights.CONTROLLERS:
        assert f"<td>{controller}</td>" in text, controller


def test_the_terminal_table_names_every_controller():
    summary = tables.Summary(
        flights.SAMPLES,
        {s.key: 2 for s in flights.SAMPLES},
        {s.key: 1 for s in flights.SAMPLES},
        {s.key: 1 for s in flights.SAMPLES},
        {("path", "pid"): {"metrics": {"rms_e": {"mean": 0.5, "ci_low": 0.4, "ci_high": 0.6}}}},
    )
    text = summary.text()
    assert "0.50 [0.40, 0.60]" in text
    for controller in summary.controllers:
        assert re.search(rf"^{re.escape(controller)} ", text, re.M), controller
    assert f"{2 * len(flights.SAMPLES)} flights" in text


@pytest.mark.skipif(
    not REQUIRED and not Path(CHROMIUM).is_file(), reason=f"no Chromium at {CHROMIUM} (make chromium installs it)"
)
def test_a_browser_opens_the_page_without_an_error_and_shows_it(report, tmp_path):
    """Headless Chromium loads the page offline (every request but the file itself refused and counted): no console
    error, no page error, every figure decoded, every table with rows; the screenshot is not blank."""
    from PIL import Image
    from playwright.sync_api import sync_playwright

    path, _ = report
    problems, requests = [], []
    home = tmp_path / "home"  # Chromium keeps an NSS database in ~/.pki: not in the user's home
    home.mkdir()
    with sync_playwright() as p:
        browser = p.chromium.launch(
            executable_path=CHROMIUM,
            args=["--no-sandbox", "--disable-gpu", "--disable-background-networking", "--disable-component-update"],
            env={**os.environ, "HOME": str(home)},
        )
        try:
            page = browser.new_page(viewport={"width": 1400, "height": 1000})
            page.on("console", lambda m: m.type == "error" and problems.append(f"console: {m.text}"))
            page.on("pageerror", lambda e: problems.append(f"page error: {e}"))

            def refuse(route):
                if route.request.url.startswith(("file:", "data:")):
                    route.continue_()
                else:
                    requests.append(route.request.url)
                    route.abort()

            page.route("**/*", refuse)
            page.goto(path.as_uri(), wait_until="load")
            images = page.eval_on_selector_all(
                "figure img", "imgs => imgs.map(i => [i.closest('figure').id, i.complete, i.naturalWidth])"
            )
            rows = {t: page.locator(f"#{t} tr").count() for t in TABLES}
            page.locator("details").first.evaluate("d => d.open = true")
            shot = page.screenshot(full_page=False)
            figure_shot = page.locator("#fig-scenes").screenshot()
        finally:
            browser.close()
    assert problems == [] and requests == []
    assert sorted(i[0] for i in images) == sorted(FIGURES)
    assert all(complete and width > 600 for _, complete, width in images), images
    assert all(n >= 3 for n in rows.values()), rows
    for png in (shot, figure_shot):
        pixels = np.asarray(Image.open(io.BytesIO(png)).convert("L"), dtype=float)
        assert pixels.std() > 10, "the screenshot is blank"
        assert len(np.unique(pixels)) > 40
    keep = os.environ.get("AUV_REPORT_SCREENSHOT")
    if keep:  # the README's picture: `AUV_REPORT_SCREENSHOT=docs/images/report.png pytest -k browser`
        Path(keep).write_bytes(figure_shot)


def test_the_command_prints_the_table_then_the_page_last(report, fmu_path):
    path, stdout = report
    lines = stdout.strip().splitlines()
    assert lines[-1] == f"report: {path.resolve().as_uri()}"
    assert any(line.startswith("controller ") for line in lines)
    # the counts are the runtime's expansion of each sample: the first `limit` scenarios of each condition
    expected = 0
    for s in flights.SAMPLES:
        n = len(suite.expand(s.suite, "test", list(s.conditions) or None, s.limit, fmu=fmu_path))
        assert f"{s.suite}: {n} scenarios" in lines[0]
        expected += n * len(s.controllers)
    assert f"\n{expected} flights on the test splits" in stdout
    assert path.stat().st_size > 100_000
