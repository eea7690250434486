"""tread edit in a real browser: Debian's headless chromium driven by Playwright, the mouse, the
keyboard and files on disk, against one editor server for the module (tread.editor on uvicorn).

The route is tests/data/editor_weave.json (20 waypoints on a VEX field, inches and degrees).
Run with TREAD_UPDATE_SCREENSHOTS=1 to refresh docs/images/editor.png.
"""

import importlib
import os
import pathlib
import shutil
import statistics
import sys
import threading
import time

import numpy as np
import pytest

from conftest import DATA, REAL, ROOT
from strict_peers import strict

CHROMIUM = pathlib.Path("/usr/bin/chromium")
WEAVE = DATA / "editor_weave.json"
PATHPLANNER = REAL / "pathplanner" / "huskie3061-2024-Amp-Collect-2nd.path"
README_SHOT = ROOT / "docs" / "images" / "editor.png"


def _require(module: str):
    """The module; missing, a skip for a developer and a failure in CI or under make test."""
    if strict():
        return importlib.import_module(module)  # the submodule itself, as importorskip returns
    return pytest.importorskip(module)


_require("starlette")
_require("uvicorn")
playwright_sync = _require("playwright.sync_api")
if not CHROMIUM.exists():
    if strict():
        raise RuntimeError(f"{CHROMIUM} is missing: tools/ensure-system host installs Debian's chromium")
    pytest.skip(f"{CHROMIUM} is missing (apt-get install chromium)", allow_module_level=True)

import uvicorn  # noqa: E402

from tread import importers  # noqa: E402
from tread import route as routes  # noqa: E402
from tread.editor.server import bind, create_app  # noqa: E402


class _Server:
    """The editor's app on uvicorn in a thread, on a free loopback port."""

    def __init__(self, route_file: pathlib.Path):
        self.sock = bind(0)
        self.url = f"http://127.0.0.1:{self.sock.getsockname()[1]}/"
        self.server = uvicorn.Server(uvicorn.Config(create_app(route_file), log_level="warning", lifespan="off"))
        self.thread = threading.Thread(target=self.server.run, kwargs={"sockets": [self.sock]}, daemon=True)

    def __enter__(self):
        self.thread.start()
        deadline = time.monotonic() + 20
        while not self.server.started:
            assert time.monotonic() < deadline, "the editor server did not start"
            time.sleep(0.02)
        return self

    def __exit__(self, *exc):
        self.server.should_exit = True
        self.thread.join(timeout=10)
        self.sock.close()


@pytest.fixture(scope="module")
def folder(tmp_path_factory):
    folder = tmp_path_factory.mktemp("editor")
    return folder


@pytest.fixture(scope="module")
def server(folder):
    shutil.copy(WEAVE, folder / "weave.json")
    with _Server(folder / "weave.json") as running:
        yield running


@pytest.fixture(scope="module")
def browser():
    with playwright_sync.sync_playwright() as p:
        instance = p.chromium.launch(executable_path=str(CHROMIUM), args=["--no-sandbox"])
        yield instance
        instance.close()


@pytest.fixture()
def page(browser, server, folder):
    shutil.copy(WEAVE, folder / "weave.json")  # every test starts from the same file
    context = browser.new_context(viewport={"width": 1400, "height": 860}, device_scale_factor=1)
    page = context.new_page()
    errors = []
    page.on("pageerror", lambda error: errors.append(str(error)))
    page.goto(server.url)
    _wait_planned(page)
    yield page
    context.close()
    assert errors == [], f"errors on the page: {errors}"


def _wait_planned(page, after: int = -1, timeout: float = 15_000):
    """Wait until the page has drawn the plan of its latest edit (and a plan newer than after)."""
    page.wait_for_function(
        "after => document.body.dataset.planned === 'yes' && window.tread && window.tread.planCount > after",
        arg=after, timeout=timeout)


def _plan_count(page) -> int:
    return page.evaluate("window.tread.planCount")


def _point_on_screen(page, index: int, path: int = 0) -> tuple[float, float]:
    """Page coordinates of waypoint index of path, from the page's view (world units, y up)."""
    return tuple(page.evaluate("""([path, index]) => {
        const s = window.tread.state();
        const p = s.document.paths[path][s.document.paths[path].builder === 'quintic' ? 'waypoints' :
                  s.document.paths[path].builder === 'bezier' ? 'control_points' : 'points'][index];
        const rect = document.getElementById('field').getBoundingClientRect();
        const flip = s.view.flip === true;
        const x = s.view.mirror !== flip ? 2 * s.view.centerX - p[0] : p[0];
        const y = flip ? 2 * s.view.centerY - p[1] : p[1];
        return [rect.left + s.view.offsetX + s.view.scale * x, rect.top + s.view.offsetY - s.view.scale * y];
    }""", [path, index]))


def _scale(page) -> float:
    return page.evaluate("window.tread.state().view.scale")


def _drag(page, index: int, dx: float, dy: float, steps: int = 8) -> None:
    """Drag waypoint index by (dx, dy) in route units with the mouse."""
    x, y = _point_on_screen(page, index)
    scale = _scale(page)
    page.mouse.move(x, y)
    page.mouse.down()
    page.mouse.move(x + dx * scale, y - dy * scale, steps=steps)
    page.mouse.up()


def _waypoints(page):
    return page.evaluate("window.tread.state().document.paths[0].waypoints")


def _variance(png: bytes) -> float:
    """Pixel variance of a screenshot (0 for a blank one)."""
    import io

    from PIL import Image

    return float(np.asarray(Image.open(io.BytesIO(png)).convert("L"), dtype=np.float64).var())


def test_drag_a_waypoint_changes_the_plan_and_saving_writes_it(page, folder):
    duration = page.inner_text("#duration")
    plot_before = page.locator("#plot-distance canvas").screenshot()
    before = _waypoints(page)
    count = _plan_count(page)
    _drag(page, 5, 0, 18)
    _wait_planned(page, count)
    after = _waypoints(page)
    assert after[5][0] == pytest.approx(before[5][0], abs=1) and after[5][1] == pytest.approx(before[5][1] + 18, abs=1)
    assert after[5][0] == round(after[5][0]) and after[5][1] == round(after[5][1])  # snapped to the 1 in grid
    assert after[5][2] == before[5][2] and after[:5] == before[:5] and after[6:] == before[6:]
    assert page.inner_text("#duration") != duration and page.inner_text("#duration").endswith(" s")
    assert page.locator("#plot-distance canvas").screenshot() != plot_before
    assert page.locator("#errors").is_hidden()
    page.click("#save")
    page.wait_for_function("document.getElementById('status').textContent.startsWith('saved')")
    saved = routes.load_route(folder / "weave.json")  # validates against the schema and builds
    assert saved.raw["paths"][0]["waypoints"][5] == after[5]
    plan = page.evaluate("window.tread.state().plan.paths[0].duration")
    assert saved.paths[0].plan(None, saved.robot_track_width()).duration == pytest.approx(plan, rel=1e-12)


def test_an_infeasible_edit_shows_the_cores_message_and_save_is_refused(page, folder):
    before = (folder / "weave.json").read_bytes()
    first = _waypoints(page)[0]
    second = _waypoints(page)[1]
    count = _plan_count(page)
    _drag(page, 1, first[0] - second[0], first[1] - second[1], steps=12)  # onto waypoint 0 (snapped)
    _wait_planned(page, count)
    assert _waypoints(page)[1][:2] == first[:2]
    errors = page.inner_text("#errors")
    assert "distance to the previous waypoint must be >= 1e-06 m, got 0 (waypoint 1)" in errors
    assert page.inner_text("#duration") == "infeasible"
    page.click("#save")
    page.wait_for_function("document.getElementById('status').className === 'error'")
    assert page.inner_text("#status").startswith("not saved: ")
    assert "(waypoint 1)" in page.inner_text("#status")
    assert (folder / "weave.json").read_bytes() == before
    count = _plan_count(page)
    page.keyboard.press("Control+z")  # undo puts the route back, and the plan with it
    _wait_planned(page, count)
    assert _waypoints(page)[1] == second and page.locator("#errors").is_hidden()


def test_undo_and_redo_with_the_keyboard(page):
    before = _waypoints(page)
    count = _plan_count(page)
    _drag(page, 10, -6, 0)
    _wait_planned(page, count)
    moved = _waypoints(page)
    assert moved != before
    page.keyboard.press("Control+z")
    assert _waypoints(page) == before
    page.keyboard.press("Control+Shift+z")
    assert _waypoints(page) == moved
    page.click("#undo")
    assert _waypoints(page) == before
    page.click("#redo")
    assert _waypoints(page) == moved


def test_add_insert_and_delete_waypoints_with_the_mouse(page):
    before = _waypoints(page)
    a, b = _point_on_screen(page, 3), _point_on_screen(page, 4)
    page.mouse.dblclick((a[0] + b[0]) / 2 + 1, (a[1] + b[1]) / 2 + 1)  # on the path: insert
    page.wait_for_function(f"window.tread.state().document.paths[0].waypoints.length === {len(before) + 1}")
    assert _waypoints(page)[:4] == before[:4] and _waypoints(page)[5:] == before[4:]
    x, y = _point_on_screen(page, 4)
    page.mouse.click(x, y, button="right")  # right-click deletes it again
    page.wait_for_function(f"window.tread.state().document.paths[0].waypoints.length === {len(before)}")
    assert _waypoints(page) == before


def test_turn_a_heading_handle_snaps_to_15_degrees(page):
    before = _waypoints(page)
    x, y = _point_on_screen(page, 7)
    heading = np.radians(before[7][2])
    hx, hy = x + 40 * np.cos(heading), y - 40 * np.sin(heading)  # the handle, 40 px along the heading
    count = _plan_count(page)
    page.mouse.move(hx, hy)
    page.mouse.down()
    page.mouse.move(x + 40 * np.cos(np.radians(100)), y - 40 * np.sin(np.radians(100)), steps=6)
    page.mouse.up()
    _wait_planned(page, count)
    assert _waypoints(page)[7][2] == pytest.approx(105.0, abs=1e-9)  # 100 degrees, snapped
    assert _waypoints(page)[7][:2] == before[7][:2]


def test_import_a_real_pathplanner_file_shows_its_warnings_and_saves_a_route(page, folder):
    expected = importers.load(PATHPLANNER)
    page.set_input_files("#import-file", str(PATHPLANNER))
    page.wait_for_function("document.getElementById('import-format').textContent.startsWith('imported')")
    _wait_planned(page)
    warnings = page.locator("#warnings li").all_inner_texts()
    assert len(warnings) == len(expected.warnings) and any("maxAngularAcceleration" in w for w in warnings)
    assert page.input_value("#file-name") == "huskie3061-2024-Amp-Collect-2nd.json"
    assert page.inner_text("#duration").endswith(" s")
    page.select_option("#field-select", "frc")
    page.click("#save")
    page.wait_for_function("document.getElementById('status').textContent.startsWith('saved')")
    saved = routes.load_route(folder / "huskie3061-2024-Amp-Collect-2nd.json")
    assert [p.name for p in saved.paths] == [p.name for p in expected.paths]


def test_simulate_animates_to_the_end_and_shows_the_summary(page):
    page.select_option("#sim-speed", "20")
    page.click("#simulate")
    page.wait_for_function("document.body.dataset.simulated === 'done'", timeout=60_000)
    summary = page.inner_text("#summary")
    assert summary.startswith("RMS cross-track ") and "against the plan" in summary
    sim = page.evaluate("window.tread.state().sim")
    assert page.input_value("#scrubber") == str(sim["run"]["time"][-1]) or float(
        page.input_value("#scrubber")) == pytest.approx(sim["run"]["time"][-1], abs=0.02)
    assert sim["summary"]["finish_time"] >= sim["summary"]["duration"] - 0.05


def test_screenshots_of_the_main_states_are_not_blank(page, tmp_path):
    field = page.locator("#field").screenshot()
    plots = page.locator("#plots").screenshot()
    assert _variance(field) > 100 and _variance(plots) > 100
    for mode, s0, s1 in (("zone", 250, 330), ("marker", 100, 110)):  # the README's picture shows both
        count = _plan_count(page)
        page.select_option("#mode", mode)
        _drag_along(page, s0, s1)
        _wait_planned(page, count)
    page.select_option("#mode", "points")
    assert page.locator("#zones li").count() == 1 and page.locator("#markers li").count() == 1
    page.select_option("#sim-speed", "20")
    page.click("#simulate")
    page.wait_for_function("document.body.dataset.simulated === 'done'", timeout=60_000)
    whole = page.screenshot()
    assert _variance(whole) > 100
    blank = page.evaluate("""() => { const c = document.createElement('canvas'); c.width = c.height = 50;
        return c.toDataURL('image/png'); }""")
    import base64

    assert _variance(base64.b64decode(blank.split(",")[1])) == 0  # the measure tells blank from drawn
    target = README_SHOT if os.environ.get("TREAD_UPDATE_SCREENSHOTS") == "1" else tmp_path / "editor.png"
    target.parent.mkdir(parents=True, exist_ok=True)
    target.write_bytes(whole)


def test_drag_to_drawn_latency_on_20_waypoints(page):
    """The page's clock from a drag step of one waypoint to the new plan drawn (the next frame
    after the canvas and plots are redrawn), median over 15 single-step drags."""
    assert len(_waypoints(page)) == 20
    page.evaluate("window.tread.timings.length = 0")
    for i in range(15):
        count = _plan_count(page)
        x, y = _point_on_screen(page, 10)
        page.mouse.move(x, y)
        page.mouse.down()
        page.mouse.move(x, y - (3 if i % 2 == 0 else -3) * _scale(page), steps=1)
        page.mouse.up()
        _wait_planned(page, count)
    latencies = page.evaluate("window.tread.timings.map(t => t.drawn - t.edit)")
    assert len(latencies) == 15
    median = statistics.median(latencies)
    print(f"\ntread edit: drag to plan drawn, 20 waypoints: median {median:.1f} ms "
          f"(min {min(latencies):.1f}, max {max(latencies):.1f}) over {len(latencies)} drags", file=sys.stderr)
    assert 0 < median < 2000  # a sanity bound; the figure itself is the README's


def _geometry_point(page, s: float) -> tuple[float, float]:
    """Page coordinates of the drawn sample of path 0 nearest to arc length s (route units)."""
    return tuple(page.evaluate("""(target) => {
        const st = window.tread.state();
        const g = st.plan.paths[0].geometry;
        let best = 0;
        g.s.forEach((s, i) => { if (Math.abs(s - target) < Math.abs(g.s[best] - target)) best = i; });
        const rect = document.getElementById('field').getBoundingClientRect();
        return [rect.left + st.view.offsetX + st.view.scale * g.x[best], rect.top + st.view.offsetY - st.view.scale * g.y[best]];
    }""", s))


def test_add_a_velocity_zone_by_dragging_along_the_path_then_undo_and_redo(page):
    duration = float(page.inner_text("#duration").split()[0])
    page.select_option("#mode", "zone")
    count = _plan_count(page)
    x0, y0 = _geometry_point(page, 40)
    x1, y1 = _geometry_point(page, 120)
    page.mouse.move(x0, y0)
    page.mouse.down()
    page.mouse.move(x1, y1, steps=10)
    page.mouse.up()
    _wait_planned(page, count)
    zones = page.evaluate("window.tread.state().document.paths[0].constraints.velocity_zones")
    assert len(zones) == 1 and zones[0]["max_velocity"] == 30  # half the route's 60 in/s
    assert zones[0]["start"] == pytest.approx(40, abs=3) and zones[0]["end"] == pytest.approx(120, abs=3)
    slowed = float(page.inner_text("#duration").split()[0])
    assert slowed > duration
    assert "velocity_zone" in page.inner_text("#binding")
    assert page.locator("#zones li").count() == 1
    page.fill("#zones li input.zone-speed", "15")  # a slower zone, typed in
    count = _plan_count(page)
    page.keyboard.press("Tab")
    _wait_planned(page, count)
    assert float(page.inner_text("#duration").split()[0]) > slowed
    page.keyboard.press("Control+z")
    page.keyboard.press("Control+z")
    assert "constraints" not in page.evaluate("window.tread.state().document.paths[0]")
    page.keyboard.press("Control+Shift+z")
    count = _plan_count(page)
    _wait_planned(page, count - 1)
    assert page.evaluate("window.tread.state().document.paths[0].constraints.velocity_zones[0].max_velocity") == 30


def test_export_downloads_the_wpilib_trajectory_of_the_plan(page, tmp_path):
    with page.expect_download() as download:
        page.click("#export")
    target = tmp_path / download.value.suggested_filename
    download.value.save_as(target)
    assert target.name == "weave.wpilib.json"
    states = __import__("json").loads(target.read_text())
    duration = page.evaluate("window.tread.state().plan.paths[0].duration")
    assert states[-1]["time"] == pytest.approx(duration, abs=1e-9)


@pytest.mark.parametrize("overwrite", [False, True])
def test_saving_over_a_file_changed_on_disk_asks_first(page, folder, overwrite):
    changed = (folder / "weave.json").read_text().replace("20 waypoints", "changed elsewhere")
    (folder / "weave.json").write_text(changed)
    count = _plan_count(page)
    _drag(page, 12, 0, -10)
    _wait_planned(page, count)
    messages = []

    def answer(dialog):
        messages.append(dialog.message)
        dialog.accept() if overwrite else dialog.dismiss()

    page.once("dialog", answer)
    page.click("#save")
    page.wait_for_function("/^(saved|not saved)/.test(document.getElementById('status').textContent)")
    assert messages and "changed on disk since it was opened" in messages[0]
    if overwrite:
        assert page.inner_text("#status").startswith("saved")
        assert routes.load_route(folder / "weave.json").raw["paths"][0]["waypoints"][12] == _waypoints(page)[12]
    else:
        assert page.inner_text("#status").startswith("not saved: ")
        assert (folder / "weave.json").read_text() == changed


def test_zoom_pan_and_the_mirrored_view_keep_points_under_the_mouse(page):
    scale = _scale(page)
    box = page.locator("#field").bounding_box()
    cx, cy = box["x"] + box["width"] / 2, box["y"] + box["height"] / 2
    page.mouse.move(cx, cy)
    page.mouse.wheel(0, -400)
    page.wait_for_function(f"window.tread.state().view.scale > {scale * 1.5}")
    offset = page.evaluate("window.tread.state().view.offsetX")
    page.mouse.move(box["x"] + 15, box["y"] + 15)  # a corner, off the path: a drag pans
    page.mouse.down()
    page.mouse.move(box["x"] + 75, box["y"] + 15, steps=4)
    page.mouse.up()
    assert page.evaluate("window.tread.state().view.offsetX") == pytest.approx(offset + 60, abs=1)
    page.click("#fit")
    page.check("#mirror")
    before = _waypoints(page)
    count = _plan_count(page)
    _drag(page, 2, -8, 0)  # the mouse moves 8 in to the left on the screen ...
    _wait_planned(page, count)
    moved = _waypoints(page)[2][0] - before[2][0]
    assert moved == pytest.approx(8, abs=1.01)  # ... which is +x on the mirrored field
    assert _waypoints(page)[2][1] == pytest.approx(before[2][1], abs=1)  # snapped to the grid
    page.uncheck("#mirror")
    page.check("#flip")  # half a turn: the same mouse move is -x and the y drag is reversed too
    before = _waypoints(page)
    count = _plan_count(page)
    _drag(page, 2, -8, 5)
    _wait_planned(page, count)
    assert _waypoints(page)[2][0] - before[2][0] == pytest.approx(8, abs=1.01)
    assert _waypoints(page)[2][1] - before[2][1] == pytest.approx(-5, abs=1.01)


def test_the_scrubber_moves_the_simulated_robot_through_time(page):
    page.select_option("#sim-speed", "20")
    page.click("#simulate")
    page.wait_for_function("document.body.dataset.simulated === 'done'", timeout=60_000)
    end = page.locator("#field").screenshot()
    page.locator("#scrubber").fill("1")
    assert page.evaluate("window.tread.state().sim") is not None
    assert page.locator("#field").screenshot() != end


def test_tangent_scale_and_reversed_from_the_side_panel(page):
    x, y = _point_on_screen(page, 5)
    page.mouse.click(x, y)  # selects waypoint 5
    assert page.evaluate("window.tread.state().selectedPoint") == 5
    assert page.input_value("#tangent-scale") == "1.2"  # tread's (WPILib's) default where the file gives none
    duration = page.inner_text("#duration")
    count = _plan_count(page)
    page.fill("#tangent-scale", "2.5")
    page.keyboard.press("Tab")
    _wait_planned(page, count)
    scales = page.evaluate("window.tread.state().document.paths[0].tangent_scales")
    assert scales == [1.2] * 5 + [2.5] + [1.2] * 14  # the others keep the default they had
    assert page.inner_text("#duration") != duration
    count = _plan_count(page)
    page.check("#reversed")
    _wait_planned(page, count)
    assert page.evaluate("window.tread.state().document.paths[0].reversed") is True
    velocity = page.evaluate("window.tread.state().plan.paths[0].samples.velocity")
    assert max(velocity) <= 1e-9 < -min(velocity)  # driven backwards: the core's signed velocity


@pytest.fixture(scope="module")
def new_route_server(tmp_path_factory):
    folder = tmp_path_factory.mktemp("new-route")
    here = os.getcwd()
    os.chdir(folder)  # tread edit without a file: a new route, saved in the current folder
    try:
        running = _Server(None)
    finally:
        os.chdir(here)
    with running:
        yield running, folder


def test_a_new_user_draws_a_route_saves_it_and_tread_sim_follows_it(browser, new_route_server):
    from tread.cli import main

    server, folder = new_route_server
    context = browser.new_context(viewport={"width": 1400, "height": 860})
    page = context.new_page()
    page.goto(server.url)
    _wait_planned(page)
    assert page.input_value("#file-name") == "route.json" and len(_waypoints(page)) == 3
    box = page.locator("#field").bounding_box()
    for fx, fy in ((0.8, 0.2), (0.7, 0.15)):  # double-click on empty field: add a waypoint at the end
        count = _plan_count(page)
        page.mouse.dblclick(box["x"] + fx * box["width"], box["y"] + fy * box["height"])
        _wait_planned(page, count)
    assert len(_waypoints(page)) == 5
    assert page.locator("#errors").is_hidden(), page.inner_text("#errors")
    page.click("#save")
    page.wait_for_function("document.getElementById('status').textContent.startsWith('saved')")
    context.close()
    route = routes.load_route(folder / "route.json")
    assert len(route.raw["paths"][0]["waypoints"]) == 5
    assert main(["sim", str(folder / "route.json"), "--out", str(folder / "out"), "--no-plot"]) == 0
    assert (folder / "out" / "route.path.telemetry.csv").stat().st_size > 1000


def _drag_along(page, s0: float, s1: float, steps: int = 10) -> None:
    """Press the mouse on path 0 at arc length s0 and drag it along the path to s1 (route units)."""
    x0, y0 = _geometry_point(page, s0)
    page.mouse.move(x0, y0)
    page.mouse.down()
    for k in range(1, steps + 1):  # along the drawn path, not straight across
        page.mouse.move(*_geometry_point(page, s0 + (s1 - s0) * k / steps))
    page.mouse.up()


def _doc_path(page, index: int = 0):
    return page.evaluate(f"window.tread.state().document.paths[{index}]")


def test_add_a_velocity_zone_and_an_event_marker_by_dragging_undo_redo_and_save(page, folder):
    page.select_option("#mode", "zone")
    count = _plan_count(page)
    _drag_along(page, 40, 120)
    _wait_planned(page, count)
    page.select_option("#mode", "marker")
    count = _plan_count(page)
    _drag_along(page, 60, 150)  # pressed at 60, let go at 150: the marker goes where it is let go
    _wait_planned(page, count)
    markers = _doc_path(page)["markers"]
    assert len(markers) == 1 and markers[0]["name"] == "marker" and set(markers[0]) == {"name", "s"}
    assert markers[0]["s"] == pytest.approx(150, abs=3) and markers[0]["s"] == round(markers[0]["s"], 1)
    resolved = page.evaluate("window.tread.state().plan.paths[0].markers")
    assert resolved[0]["s"] == pytest.approx(markers[0]["s"], abs=1e-6)  # the core's place is the file's
    assert page.inner_text("#markers li .marker-place") == f"({resolved[0]['s']:.1f} in, {resolved[0]['t']:.2f} s)"
    count = _plan_count(page)
    _drag_along(page, markers[0]["s"], 200)  # its diamond, dragged further along
    _wait_planned(page, count)
    assert len(_doc_path(page)["markers"]) == 1
    assert _doc_path(page)["markers"][0]["s"] == pytest.approx(200, abs=3)
    place = page.evaluate("window.tread.state().plan.paths[0].markers[0]")
    count = _plan_count(page)
    page.fill("#markers li input.marker-name", "intake_on")
    page.keyboard.press("Tab")
    _wait_planned(page, count)
    count = _plan_count(page)
    page.select_option("#markers li select.marker-anchor", "before_end_t")  # re-anchored where it is
    _wait_planned(page, count)
    marker = _doc_path(page)["markers"][0]
    duration = page.evaluate("window.tread.state().plan.paths[0].duration")
    assert set(marker) == {"name", "before_end_t"} and marker["name"] == "intake_on"
    assert marker["before_end_t"] == pytest.approx(duration - place["t"], abs=0.002)
    assert page.evaluate("window.tread.state().plan.paths[0].markers[0].s") == pytest.approx(place["s"], abs=0.5)
    zones = _doc_path(page)["constraints"]["velocity_zones"]
    for _ in range(4):  # anchor, name, move, add: the marker is gone, the zone stays
        page.click("#undo")
    assert "markers" not in _doc_path(page) and _doc_path(page)["constraints"]["velocity_zones"] == zones
    page.click("#undo")
    assert "constraints" not in _doc_path(page)
    for _ in range(5):
        page.click("#redo")
    assert _doc_path(page)["markers"] == [marker] and _doc_path(page)["constraints"]["velocity_zones"] == zones
    assert page.locator("#redo").is_disabled()
    _wait_planned(page)
    assert page.locator("#errors").is_hidden()
    page.click("#save")
    page.wait_for_function("document.getElementById('status').textContent.startsWith('saved')")
    saved = routes.load_route(folder / "weave.json")  # validates against the schema and builds
    assert saved.raw["paths"][0]["markers"] == [marker]
    assert saved.raw["paths"][0]["constraints"]["velocity_zones"] == zones
    spec = saved.paths[0]
    schedule = spec.marker_schedule(spec.plan(spec.build(), saved.robot_track_width()))
    assert schedule.name(0) == "intake_on" and schedule.resolved(0).distance / 0.0254 == pytest.approx(200, abs=3.5)


def test_export_the_cpp_header_and_the_lemlib_refusal_of_a_quintic_path(page, folder, tmp_path):
    from tread.cpp_export import export_cpp

    page.select_option("#export-format", "cpp")
    with page.expect_download() as download:
        page.click("#export")
    target = tmp_path / download.value.suggested_filename
    download.value.save_as(target)
    assert target.name == "weave.hpp"
    # the route as the page sends it: JSON text, in which the file's -0.0 is 0
    document = __import__("json").loads(page.evaluate("JSON.stringify(window.tread.state().document)"))
    expected = export_cpp(routes.parse_route(document, "weave.json"), "weave", generator="tread edit")
    assert target.read_text() == expected and "namespace weave {" in expected
    page.select_option("#export-format", "jerryio")
    page.click("#export")
    page.wait_for_function("document.getElementById('status').className === 'error'")
    assert "only bezier paths export to LemLib" in page.inner_text("#status")


@pytest.fixture(scope="module")
def skills_server(tmp_path_factory):
    """The editor on a copy of tread's built-in vex_skills route: a bezier, a smoothed and a quintic path."""
    folder = tmp_path_factory.mktemp("skills")
    shutil.copy(routes.builtin_routes()["vex_skills"], folder / "skills.json")
    with _Server(folder / "skills.json") as running:
        yield running, folder


@pytest.fixture()
def skills_page(browser, skills_server):
    server, folder = skills_server
    shutil.copy(routes.builtin_routes()["vex_skills"], folder / "skills.json")
    context = browser.new_context(viewport={"width": 1400, "height": 860}, device_scale_factor=1)
    page = context.new_page()
    errors = []
    page.on("pageerror", lambda error: errors.append(str(error)))
    page.goto(server.url)
    _wait_planned(page)
    yield page
    context.close()
    assert errors == [], f"errors on the page: {errors}"


def _controls(page):
    return page.evaluate("window.tread.state().document.paths[0].control_points")


def _drag_point(page, index: int, dx: float, dy: float) -> None:
    x, y = _point_on_screen(page, index)
    scale = _scale(page)
    page.mouse.move(x, y)
    page.mouse.down()
    page.mouse.move(x + dx * scale, y - dy * scale, steps=6)
    page.mouse.up()


def test_bezier_handles_a_control_turns_its_twin_and_an_anchor_carries_both(skills_page):
    page = skills_page
    before = _controls(page)
    count = _plan_count(page)
    _drag_point(page, 2, 0, -8)  # the control before the anchor at (0, -12)
    _wait_planned(page, count)
    after = _controls(page)
    anchor, c2, c4 = np.array(after[3]), np.array(after[2]), np.array(after[4])
    assert after[3] == before[3] and after[2] == [before[2][0], before[2][1] - 8]
    u, v = c2 - anchor, c4 - anchor
    assert abs(u[0] * v[1] - u[1] * v[0]) < 1e-6 and u @ v < 0  # a smooth joint: opposite, on one line
    assert np.linalg.norm(v) == pytest.approx(np.linalg.norm(np.subtract(before[4], before[3])), abs=1e-6)
    count = _plan_count(page)
    page.keyboard.down("Alt")  # Alt: a corner, the twin stays
    _drag_point(page, 4, 0, 6)
    page.keyboard.up("Alt")
    _wait_planned(page, count)
    cornered = _controls(page)
    assert cornered[2] == after[2]
    assert cornered[4] == [pytest.approx(after[4][0], abs=0.5), pytest.approx(after[4][1] + 6, abs=0.5)]  # on the grid
    count = _plan_count(page)
    _drag_point(page, 3, 4, 4)  # the anchor: both handles move with it
    _wait_planned(page, count)
    moved = _controls(page)
    for i in (2, 3, 4):
        assert moved[i] == [pytest.approx(cornered[i][0] + 4, abs=1e-9), pytest.approx(cornered[i][1] + 4, abs=1e-9)]
    assert moved[:2] == cornered[:2] and moved[5:] == cornered[5:]
    assert page.locator("#errors").is_hidden()


def test_jerryio_export_of_a_bezier_path_is_tread_exports_text(skills_page, skills_server, tmp_path):
    from tread.lemlib_export import export_lemlib

    _, folder = skills_server
    page = skills_page
    page.select_option("#export-format", "jerryio")
    with page.expect_download() as download:
        page.click("#export")
    target = tmp_path / download.value.suggested_filename
    download.value.save_as(target)
    assert target.name == "sweep.txt"
    assert target.read_text() == export_lemlib(routes.load_route(folder / "skills.json"), "sweep")


def test_simulate_runs_the_whole_route_path_after_path(skills_page):
    page = skills_page
    page.select_option("#sim-speed", "20")
    assert page.input_value("#sim-scope") == "route"
    page.click("#simulate")
    page.wait_for_function("document.body.dataset.simulated === 'done'", timeout=90_000)
    assert page.inner_text("#summary").endswith("the whole route (sweep, smoothed_corner, to_corner)")
    assert page.locator("#legs li").count() == 3
    sim = page.evaluate("window.tread.state().sim")
    planned = page.evaluate("window.tread.state().plan.paths.map(p => p.duration)")
    assert sim["summary"]["duration"] == pytest.approx(sum(planned), rel=1e-9)
    legs = sim["run"]["leg"]  # the last top-level step started: the command starts with the turn (LemLib's order)
    assert legs[0] == 0 and legs[-1] == 2 and all(b >= a for a, b in zip(legs, legs[1:]))
    assert float(page.input_value("#scrubber")) == pytest.approx(sim["run"]["time"][-1], abs=0.02)
    page.select_option("#sim-scope", "path")  # the selected path alone
    page.click("#simulate")
    page.wait_for_function("document.getElementById('summary').textContent.endsWith('path sweep')", timeout=60_000)
    assert page.locator("#legs li").count() == 0


def _steps(page):
    return page.evaluate("window.tread.state().document.routine ?? null")


def test_routine_steps_added_edited_reordered_by_dragging_deleted_with_undo(page):
    for kind in ("move_to_point", "turn_to_heading", "wait", "command"):
        page.select_option("#step-kind", kind)
        page.click("#add-step")
    steps = _steps(page)
    assert [s["step"] for s in steps] == ["move_to_point", "turn_to_heading", "wait", "command"]
    last = _waypoints(page)[-1]
    assert steps[0] == {"step": "move_to_point", "x": last[0], "y": last[1]}  # at the path's last waypoint
    assert page.locator("#routine li.step").count() == 4
    page.drag_and_drop("#routine li:nth-child(3) .step-grip", "#routine li:nth-child(1)",
                       target_position={"x": 30, "y": 2})  # the wait, dropped above the first step
    assert [s["step"] for s in _steps(page)] == ["wait", "move_to_point", "turn_to_heading", "command"]
    page.drag_and_drop("#routine li:nth-child(1) .step-grip", "#routine li:nth-child(4)",
                       target_position={"x": 30, "y": 20})  # and below the last
    order = ["move_to_point", "turn_to_heading", "command", "wait"]
    assert [s["step"] for s in _steps(page)] == order
    assert page.locator("#routine li .step-kind").all_inner_texts() == [f"{i + 1}. {k}" for i, k in enumerate(order)]
    page.fill("#routine li:nth-child(1) .field-x input", "10")
    page.keyboard.press("Tab")
    assert _steps(page)[0]["x"] == 10
    page.fill("#routine li:nth-child(2) .field-heading input", "north")  # refused, said, put back
    page.keyboard.press("Tab")
    assert "heading must be a number" in page.inner_text("#status") and _steps(page)[1]["heading"] == steps[1]["heading"]
    page.select_option("#routine li:nth-child(2) .field-direction select", "clockwise")
    assert _steps(page)[1]["direction"] == "clockwise"
    page.click("#routine li:nth-child(4) .step-remove")
    assert [s["step"] for s in _steps(page)] == order[:3]
    page.click("#undo")  # the removed wait comes back
    assert [s["step"] for s in _steps(page)] == order
    page.click("#undo")
    page.click("#undo")
    assert "direction" not in _steps(page)[1] and _steps(page)[0]["x"] == last[0]
    page.click("#undo")
    assert [s["step"] for s in _steps(page)] == ["wait", "move_to_point", "turn_to_heading", "command"]
    page.click("#redo")
    assert [s["step"] for s in _steps(page)] == order
    for _ in range(6):
        page.click("#undo")
    assert _steps(page) is None  # no steps: no routine section


def test_a_routine_is_validated_by_the_server_its_bad_step_marked_and_it_saves(page, folder):
    for kind in ("move_to_point", "turn_to_heading", "follow", "command", "wait_until"):
        count = _plan_count(page)
        page.select_option("#step-kind", kind)
        page.click("#add-step")
        _wait_planned(page, count)
    assert page.locator("#errors").is_hidden(), page.inner_text("#errors")
    count = _plan_count(page)
    page.select_option("#routine li:nth-child(5) .field-until select", "event")
    page.fill("#routine li:nth-child(5) .field-until input", "nope")
    page.keyboard.press("Tab")
    _wait_planned(page, count)
    assert _steps(page)[4] == {"step": "wait_until", "event": "nope"}
    assert "routine[4].event: no marker named 'nope'" in page.inner_text("#errors")  # the loader's message
    assert page.locator("#routine li.step-error").count() == 1
    assert page.get_attribute("#routine li:nth-child(5)", "class") == "step step-error"
    before = (folder / "weave.json").read_bytes()
    page.click("#save")
    page.wait_for_function("document.getElementById('status').className === 'error'")
    assert "routine[4].event" in page.inner_text("#status") and (folder / "weave.json").read_bytes() == before
    count = _plan_count(page)
    page.select_option("#routine li:nth-child(5) .field-until select", "fraction")
    page.fill("#routine li:nth-child(5) .field-until input", "0.25")
    page.keyboard.press("Tab")
    _wait_planned(page, count)
    assert page.locator("#errors").is_hidden() and page.locator("#routine li.step-error").count() == 0
    page.click("#save")
    page.wait_for_function("document.getElementById('status').textContent.startsWith('saved')")
    saved = routes.load_route(folder / "weave.json")  # validates the routine section too
    assert saved.raw["routine"] == _steps(page)
    assert [step.step for step in saved.routine] == ["move_to_point", "turn_to_heading", "follow", "command", "wait_until"]
    assert saved.routine[2].fields["path"] == "weave" and saved.routine[4].fields["fraction"] == 0.25
    last = _waypoints(page)[-1]
    assert saved.routine[0].fields["x"] == pytest.approx(last[0] * 0.0254)  # inches in the file, SI loaded


def test_drag_an_end_of_a_velocity_zone_along_the_path(page):
    page.select_option("#mode", "zone")
    count = _plan_count(page)
    _drag_along(page, 40, 120)
    _wait_planned(page, count)
    first = _doc_path(page)["constraints"]["velocity_zones"]
    count = _plan_count(page)
    _drag_along(page, first[0]["end"], 170)  # its end, grabbed and dragged further: the start stays
    _wait_planned(page, count)
    zones = _doc_path(page)["constraints"]["velocity_zones"]
    assert len(zones) == 1 and zones[0]["start"] == first[0]["start"] and zones[0]["end"] == pytest.approx(170, abs=3)
    count = _plan_count(page)
    _drag_along(page, zones[0]["start"], 10)  # and its start back
    _wait_planned(page, count)
    moved = _doc_path(page)["constraints"]["velocity_zones"]
    assert len(moved) == 1 and moved[0]["start"] == pytest.approx(10, abs=3) and moved[0]["end"] == zones[0]["end"]
    page.click("#undo")
    page.click("#undo")
    assert _doc_path(page)["constraints"]["velocity_zones"] == first


def test_drag_a_tangent_control_sets_the_waypoints_heading_and_tangent_scale(page):
    before = _waypoints(page)
    j = 7
    p, q = np.array(before[j][:2]), np.array(before[j + 1][:2])
    chord = float(np.linalg.norm(q - p))
    heading = np.radians(before[j][2])
    direction = np.array([np.cos(heading), np.sin(heading)])
    x, y = _point_on_screen(page, j)
    scale = _scale(page)
    reach = 1.2 * chord / 5  # the control after the waypoint: tangent scale 1.2 (default) x chord / 5
    cx, cy = x + reach * scale * direction[0], y - reach * scale * direction[1]
    target = np.radians(60)
    count = _plan_count(page)
    page.mouse.move(cx, cy)
    page.mouse.down()
    page.mouse.move(x + 2 * reach * scale * np.cos(target), y - 2 * reach * scale * np.sin(target), steps=6)
    page.mouse.up()  # twice as far, at 60 degrees
    _wait_planned(page, count)
    after = _waypoints(page)
    assert after[j][2] == pytest.approx(60, abs=1e-9) and after[j][:2] == before[j][:2]
    scales = page.evaluate("window.tread.state().document.paths[0].tangent_scales")
    assert scales[j] == pytest.approx(2.4, abs=0.05) and scales[:j] + scales[j + 1:] == [1.2] * 19
    assert page.input_value("#tangent-scale") == str(scales[j])  # the waypoint is selected, its scale shown
    page.click("#undo")
    assert _waypoints(page) == before
    assert "tangent_scales" not in _doc_path(page)


def _world_on_screen(page, x: float, y: float) -> tuple[float, float]:
    """Page coordinates of field point (x, y) in route units (the view unmirrored)."""
    return tuple(page.evaluate("""([x, y]) => {
        const s = window.tread.state();
        const rect = document.getElementById('field').getBoundingClientRect();
        return [rect.left + s.view.offsetX + s.view.scale * x, rect.top + s.view.offsetY - s.view.scale * y];
    }""", [x, y]))


def test_a_move_steps_target_is_dragged_on_the_field(page):
    page.select_option("#step-kind", "move_to_point")
    page.click("#add-step")
    page.fill("#routine li:nth-child(1) .field-x input", "0")
    page.keyboard.press("Tab")
    page.fill("#routine li:nth-child(1) .field-y input", "60")
    page.keyboard.press("Tab")
    assert _steps(page) == [{"step": "move_to_point", "x": 0, "y": 60}]
    count = _plan_count(page)
    x0, y0 = _world_on_screen(page, 0, 60)
    x1, y1 = _world_on_screen(page, 24, 48)
    page.mouse.move(x0, y0)
    page.mouse.down()
    page.mouse.move(x1, y1, steps=6)
    page.mouse.up()
    _wait_planned(page, count)
    assert _steps(page) == [{"step": "move_to_point", "x": 24, "y": 48}]  # snapped to the grid
    assert page.input_value("#routine li:nth-child(1) .field-x input") == "24"
    assert page.locator("#errors").is_hidden()
    page.click("#undo")
    assert _steps(page) == [{"step": "move_to_point", "x": 0, "y": 60}]


def test_simulate_runs_the_routine_once_the_route_has_one(skills_page):
    page = skills_page
    for kind in ("follow", "turn_to_heading", "command"):
        count = _plan_count(page)
        page.select_option("#step-kind", kind)
        page.click("#add-step")
        _wait_planned(page, count)
    assert page.locator("#errors").is_hidden(), page.inner_text("#errors")
    page.select_option("#sim-speed", "20")
    page.click("#simulate")
    page.wait_for_function("document.body.dataset.simulated === 'done'", timeout=90_000)
    summary = page.inner_text("#summary")
    assert summary.startswith("routine done at ") and "3 steps" in summary
    sim = page.evaluate("window.tread.state().sim")
    assert sim["routine"] is True and sim["summary"]["done"] is True
    lines = page.locator("#legs li").all_inner_texts()
    assert lines == [line.strip() for line in sim["lines"]] and any("step 0 follow" in line for line in lines)
    legs = sim["run"]["leg"]  # the last top-level step started: the command starts with the turn (LemLib's order)
    assert legs[0] == 0 and legs[-1] == 2 and all(b >= a for a, b in zip(legs, legs[1:]))
