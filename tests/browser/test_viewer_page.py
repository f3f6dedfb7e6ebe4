"""`uam view`'s page in headless Chromium (Debian's chromium and chromium-driver, python3-selenium).

The page is driven as a user drives it (pointer drags, keys, the scrubber) and read through its
hook (window.uam) and the data attributes of what it draws, never from pixels. What it draws is
checked against `uam eval` run as a separate process on the same poses.
"""
import base64
import json
import math
import re
import os
import subprocess
import sys
import time
import urllib.parse

import pytest
from selenium.webdriver.common.action_chains import ActionChains
from selenium.webdriver.common.by import By
from selenium.webdriver.common.keys import Keys
from selenium.webdriver.support.ui import WebDriverWait

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), os.pardir))
import headless_chromium  # noqa: E402 (tests/headless_chromium.py)
import uam_view  # noqa: E402 (tests/uam_view.py)

UAM = os.environ["UAM_BINARY"]
ASSETS = os.environ["UAM_VIEWER_ASSETS"]
AGREEMENT = 1e-9  # page's frames vs `uam eval`'s (both are the same doubles; JSON round trip)


@pytest.fixture(scope="module")
def server():
    with uam_view.serving(UAM, ASSETS) as url:  # Ctrl-C stops it: exit 0 and its last word
        yield url


@pytest.fixture(scope="module")
def browser():
    driver = headless_chromium.start(1400, 900, console_log=True)
    yield driver
    driver.quit()


def settle(driver):
    """Waits until the page has its answers for what it shows."""
    WebDriverWait(driver, 30).until(
        lambda d: d.execute_script("return !!(window.uam && window.uam.ready)"))
    driver.execute_async_script(
        "const done = arguments[arguments.length - 1];"
        "window.uam.ready.then(() => window.uam.idle()).then(() => done(true));")


def open_page(driver, url):
    driver.get(url)
    settle(driver)


def config(driver):
    return driver.execute_script("return window.uam.config")


def results(driver):
    return driver.execute_script("return window.uam.results()")


def severe_logs(driver):
    return [e for e in driver.get_log("browser") if e["level"] == "SEVERE"]


def uam_eval(lines):
    out = subprocess.run([UAM, "eval"], input=lines, capture_output=True, text=True, check=False)
    return [json.loads(l) for l in out.stdout.splitlines()]


def largest_difference(a, b):
    """Largest |a - b| over nested lists of numbers of the same shape."""
    if isinstance(a, (int, float)):
        return abs(a - b)
    assert len(a) == len(b)
    return max((largest_difference(x, y) for x, y in zip(a, b)), default=0.0)


def carrier_2d(first, v):
    """The carrier from the first pose to the triangle v, built here: x -> v0 + E E0^-1 (x - p0),
    as CSS's matrix(a, b, c, d, e, f) orders it (x' = a x + c y + e, y' = b x + d y + f)."""
    e0 = [[first[1][r] - first[0][r], first[2][r] - first[0][r]] for r in range(2)]
    e = [[v[1][r] - v[0][r], v[2][r] - v[0][r]] for r in range(2)]
    det = e0[0][0] * e0[1][1] - e0[0][1] * e0[1][0]
    inv = [[e0[1][1] / det, -e0[0][1] / det], [-e0[1][0] / det, e0[0][0] / det]]
    lin = [[sum(e[r][j] * inv[j][c] for j in range(2)) for c in range(2)] for r in range(2)]
    shift = [v[0][r] - lin[r][0] * first[0][0] - lin[r][1] * first[0][1] for r in range(2)]
    return [lin[0][0], lin[1][0], lin[0][1], lin[1][1], shift[0], shift[1]]


def carried_2d(m, x):
    """The point x under the CSS-ordered map m."""
    return [m[0] * x[0] + m[2] * x[1] + m[4], m[1] * x[0] + m[3] * x[1] + m[5]]


def vertex(driver, pose, index):
    return driver.find_element(
        By.CSS_SELECTOR, f'#panels svg circle.vertex[data-pose="{pose}"][data-vertex="{index}"]')


def test_page_loads_with_every_default_motion_and_no_console_errors(browser, server):
    open_page(browser, server)
    drawn = {e.get_attribute("data-method")
             for e in browser.find_elements(By.CSS_SELECTOR, "#panels polygon.frame")}
    assert drawn == set(config(browser)["methods"])
    # The readout: K(t) is constant along each of the default motions (SAM and UAMs), and the
    # measures of `uam compare` agree.
    page = results(browser)
    for method in config(browser)["methods"]:
        spread = browser.find_element(By.CSS_SELECTOR, f'.spread[data-method="{method}"]')
        k = page[method]["state"]["local_acceleration"]
        assert float(spread.get_attribute("data-spread")) < 1e-9 * (1 + max(map(abs, sum(k, []))))
        measures = page[method]["measures"]
        assert measures["exists"]
        assert measures["local_acceleration_deviation_max"] < \
            1e-8 * (1 + measures["local_acceleration_mean_norm"])
        assert browser.find_elements(By.CSS_SELECTOR, f'tr.measures[data-method="{method}"]')
    assert severe_logs(browser) == []


def test_t_outside_the_poses_extends_the_closed_forms_and_not_the_blends(browser, server):
    state = {"methods": ["uam-mid", "lerp"], "range": [-0.5, 1.5], "t": 1.3}
    open_page(browser, server + "#" + json.dumps(state).replace(" ", ""))
    page = results(browser)
    assert page["uam-mid"]["frame"]["t"] == 1.3
    lines = [json.loads(l) for l in browser.execute_script("return window.uam.evalLines()").splitlines()]
    uam_mid = next(l for l in lines if l["id"] == "uam-mid")
    assert uam_mid["times"][0] == -0.5 and uam_mid["times"][-1] == 1.5
    lerp = next(l for l in lines if l["id"] == "lerp")
    assert lerp["times"][0] == 0 and lerp["times"][-1] == 1
    uam_mid["times"] = [1.3]
    answer = uam_eval(json.dumps(uam_mid) + "\n")[0]
    assert largest_difference(page["uam-mid"]["frame"]["vertices"], answer["frames"][0]) < AGREEMENT
    missing = browser.find_element(By.CSS_SELECTOR, 'text.missing[data-method="lerp"]')
    assert "defined on [0, 1] only" in missing.text
    assert severe_logs(browser) == []


def test_a_dragged_vertex_moves_by_the_pixels_and_the_drawing_matches_uam_eval(browser, server):
    open_page(browser, server)
    before = config(browser)["poses"]["2"][1][0]
    ppu = browser.execute_script("return window.uam.views()[0].ppu")
    ActionChains(browser).drag_and_drop_by_offset(vertex(browser, 1, 0), 40, -30).perform()
    settle(browser)
    after = config(browser)["poses"]["2"][1][0]
    assert abs(after[0] - (before[0] + 40 / ppu)) < 1e-9 * (1 + abs(before[0]))
    assert abs(after[1] - (before[1] + 30 / ppu)) < 1e-9 * (1 + abs(before[1]))

    # The trails and frames the page drew are `uam eval`'s on the poses it holds (lines made
    # here, not by the page: two-pose methods take P0 and P2, uam-mid all three).
    page = results(browser)
    t = config(browser)["t"]
    poses = config(browser)["poses"]["2"]
    answers = {}
    for method in config(browser)["methods"]:
        line = {"id": method, "method": method,
                "poses": poses if method == "uam-mid" else [poses[0], poses[2]]}
        line["times"] = page[method]["trail"]["times"]
        assert line["times"][0] == 0 and line["times"][-1] == 1 and len(line["times"]) > 100
        answer = uam_eval(json.dumps(line) + "\n")[0]
        assert answer["exists"], answer
        assert largest_difference(page[method]["trail"]["frames"], answer["frames"]) < AGREEMENT
        answers[method] = answer
        line["times"] = [t]
        current = uam_eval(json.dumps(line) + "\n")[0]
        assert largest_difference(page[method]["frame"]["vertices"], current["frames"][0]) < AGREEMENT

    # The polylines on screen are those frames, to the 0.01 px the page writes.
    view = browser.execute_script("const v = window.uam.views()[0];"
                                  "return [v.center, v.ppu, v.width, v.height];")
    (cx, cy), ppu, width, height = view
    for method, answer in answers.items():
        for index in range(3):
            polyline = browser.find_element(
                By.CSS_SELECTOR,
                f'polyline.trail[data-method="{method}"][data-vertex="{index}"]')
            points = [tuple(map(float, p.split(","))) for p in
                      polyline.get_attribute("points").split()]
            world = [[cx + (x - width / 2) / ppu, cy - (y - height / 2) / ppu] for x, y in points]
            expected = [frame[index] for frame in answer["frames"]]
            assert largest_difference(world, expected) < 0.006 / ppu
    assert severe_logs(browser) == []


def test_play_pause_and_scrub_change_t_as_shown(browser, server):
    open_page(browser, server)
    shown = lambda: float(browser.find_element(By.ID, "t-value").text)
    play = browser.find_element(By.ID, "play")
    start = config(browser)["t"]
    play.click()
    time.sleep(1.0)
    play.click()  # pause
    settle(browser)
    paused = config(browser)["t"]
    assert paused != start
    assert abs(shown() - paused) < 1e-3
    time.sleep(0.6)
    assert config(browser)["t"] == paused

    # The scrubber: a position of 250 of 1000 on [0, 1] is t = 0.25, and the frame is drawn there.
    browser.execute_script(
        "const s = document.getElementById('scrubber'); s.value = 250;"
        "s.dispatchEvent(new Event('input'));")
    settle(browser)
    assert abs(config(browser)["t"] - 0.25) < 1e-12
    assert abs(shown() - 0.25) < 1e-12
    assert all(abs(r["frame"]["t"] - 0.25) < 1e-12 for r in results(browser).values())
    # Keys step it: End is the end of the range, and a left arrow 0.01 before it.
    body = browser.find_element(By.TAG_NAME, "body")
    body.send_keys(Keys.END)
    body.send_keys(Keys.ARROW_LEFT)
    settle(browser)
    assert abs(config(browser)["t"] - 0.99) < 1e-12
    assert browser.find_element(By.ID, "scrubber").get_attribute("value") == "990"


def test_space_shows_and_hides_the_help(browser, server):
    open_page(browser, server)
    help_box = browser.find_element(By.ID, "help")
    assert not help_box.is_displayed()
    browser.find_element(By.TAG_NAME, "body").send_keys(" ")
    assert help_box.is_displayed()
    assert "existence overlay" in help_box.text
    browser.find_element(By.TAG_NAME, "body").send_keys(" ")
    assert not help_box.is_displayed()


def test_the_url_holds_the_configuration(browser, server):
    open_page(browser, server)
    ActionChains(browser).drag_and_drop_by_offset(vertex(browser, 2, 1), -25, 15).perform()
    settle(browser)
    time.sleep(0.7)  # the address is rewritten at most twice a second
    moved = config(browser)["poses"]["2"]
    url = browser.current_url
    assert "#" in url
    browser.get("about:blank")
    open_page(browser, url)
    assert config(browser)["poses"]["2"] == moved


def test_a_motion_that_does_not_exist_says_why_where_it_would_be_drawn(browser, server):
    # P1 is P0 mirrored: its relative motion has a negative eigenvalue, so no real SAM exists.
    state = {"poses": {"2": [[[0, 0], [1, 0], [0, 1]], [[2, 1], [3, 1.5], [2.2, 2]],
                             [[0, 0], [-1, 0], [0, 1]]]},
             "methods": ["sam", "uam-mid"]}
    open_page(browser, server + "#" + json.dumps(state).replace(" ", ""))
    missing = browser.find_element(By.CSS_SELECTOR, 'text.missing[data-method="sam"]')
    assert "no-real-solution" in missing.text
    assert "eigenvalue" in missing.text
    line = json.loads(browser.execute_script("return window.uam.evalLines()").splitlines()[0])
    assert uam_eval(json.dumps(line) + "\n")[0]["reason"] == "no-real-solution"
    assert severe_logs(browser) == []


def cell_under_vertex_agrees(browser, grid, line):
    """Whether the existence cell under the dragged vertex (pose 1, vertex 2) says what `uam eval`
    says of `line` (its method and key times) on the poses with that vertex at the cell's centre."""
    poses = config(browser)["poses"]["2"]
    x, y = poses[1][2]
    g = grid["grid"]
    col = math.floor((x - g["x"][0]) / (g["x"][1] - g["x"][0]) * g["nx"])
    row = math.floor((y - g["y"][0]) / (g["y"][1] - g["y"][0]) * g["ny"])
    poses[1][2] = [g["x"][0] + (col + 0.5) * (g["x"][1] - g["x"][0]) / g["nx"],
                   g["y"][0] + (row + 0.5) * (g["y"][1] - g["y"][0]) / g["ny"]]
    answer = uam_eval(json.dumps(dict(line, poses=poses, times=[0.5])) + "\n")[0]
    return (grid["cells"][row * g["nx"] + col] == 0) == answer["exists"]


def test_dragging_a_vertex_maps_where_it_can_go(browser, server):
    open_page(browser, server)
    actions = ActionChains(browser)
    actions.click_and_hold(vertex(browser, 1, 2)).move_by_offset(12, 8).perform()
    settle(browser)
    grid = browser.execute_script("return window.uam.existence()")
    ActionChains(browser).release().perform()
    settle(browser)
    assert grid is not None and len(grid["cells"]) == grid["grid"]["nx"] * grid["grid"]["ny"]
    assert grid["method"] == "uam-mid" and grid["drag"] == {"pose": 1, "vertex": 2}
    assert browser.find_elements(By.CSS_SELECTOR, "#panels image.existence")
    # The cell under the vertex says what `uam eval` says of the poses with the vertex at the
    # cell's centre.
    assert cell_under_vertex_agrees(browser, grid, {"method": "uam-mid"})


def test_three_d_drags_a_vertex_in_the_view_plane(browser, server):
    open_page(browser, server)
    browser.find_element(By.TAG_NAME, "body").send_keys("d")
    settle(browser)
    assert config(browser)["dim"] == 3
    frames = results(browser)["uam-mid"]["trail"]["frames"]
    assert len(frames[0]) == 4 and len(frames[0][0]) == 3
    before = config(browser)["poses"]["3"][0][3]
    basis = browser.execute_script(
        "const v = window.uam.views()[0]; return [v.right, v.up, v.forward, v.ppu];")
    right, up, forward, ppu = basis
    ActionChains(browser).drag_and_drop_by_offset(vertex(browser, 0, 3), 30, 20).perform()
    settle(browser)
    after = config(browser)["poses"]["3"][0][3]
    delta = [a - b for a, b in zip(after, before)]
    dot = lambda a, b: sum(x * y for x, y in zip(a, b))
    assert abs(dot(delta, forward)) < 1e-9
    assert abs(dot(delta, right) - 30 / ppu) < 1e-9
    assert abs(dot(delta, up) + 20 / ppu) < 1e-9
    lines = browser.execute_script("return window.uam.evalLines()")
    answers = {a["id"]: a for a in uam_eval(lines)}
    page = results(browser)
    for method, answer in answers.items():
        if answer["exists"]:
            assert largest_difference(page[method]["trail"]["frames"], answer["frames"]) < AGREEMENT
    assert severe_logs(browser) == []


def test_dragging_a_key_time_moves_the_middle_pose_of_uam_mid(browser, server):
    open_page(browser, server)
    marker = browser.find_element(By.CSS_SELECTOR, "#key-times path.inner")
    ActionChains(browser).drag_and_drop_by_offset(marker, -60, 0).perform()
    settle(browser)
    keys = config(browser)["keyTimes"]
    assert keys is not None and 0 < keys[1] < 0.5
    line = next(json.loads(l) for l in
                browser.execute_script("return window.uam.evalLines()").splitlines()
                if json.loads(l)["id"] == "uam-mid")
    assert line["key_times"] == keys
    answer = uam_eval(json.dumps(line) + "\n")[0]
    assert largest_difference(results(browser)["uam-mid"]["trail"]["frames"],
                              answer["frames"]) < AGREEMENT
    # The motion meets its middle pose at the new key time.
    line["times"] = [keys[1]]
    at = uam_eval(json.dumps(line) + "\n")[0]["frames"][0]
    assert largest_difference(at, config(browser)["poses"]["2"][1]) < 1e-9
    assert severe_logs(browser) == []


def centroid(pose):
    return [sum(p[k] for p in pose) / len(pose) for k in range(len(pose[0]))]


def distances(pose):
    return [math.dist(pose[i], pose[j]) for i in range(len(pose)) for j in range(i)]


def handle(driver, kind, pose):
    return driver.find_element(By.CSS_SELECTOR, f'#panels svg .handle.{kind}[data-pose="{pose}"]')


def test_the_handles_move_turn_and_scale_a_whole_pose(browser, server):
    open_page(browser, server)
    ppu = browser.execute_script("return window.uam.views()[0].ppu")
    before = config(browser)["poses"]["2"][2]
    ActionChains(browser).drag_and_drop_by_offset(handle(browser, "translate", 2), 20, 10).perform()
    settle(browser)
    moved = config(browser)["poses"]["2"][2]
    for p, q in zip(before, moved):
        assert abs(q[0] - p[0] - 20 / ppu) < 1e-9 and abs(q[1] - p[1] + 10 / ppu) < 1e-9
    # The circle turns the pose about its centroid: a rigid turn, the centroid fixed.
    ActionChains(browser).drag_and_drop_by_offset(handle(browser, "rotate", 2), 25, 20).perform()
    settle(browser)
    turned = config(browser)["poses"]["2"][2]
    assert largest_difference(centroid(turned), centroid(moved)) < 1e-9
    assert largest_difference(distances(turned), distances(moved)) < 1e-9
    assert largest_difference(turned, moved) > 1e-3
    # The diamond scales it about its centroid: every distance by one factor.
    ActionChains(browser).drag_and_drop_by_offset(handle(browser, "scale", 2), 15, 0).perform()
    settle(browser)
    scaled = config(browser)["poses"]["2"][2]
    assert largest_difference(centroid(scaled), centroid(turned)) < 1e-9
    ratios = [a / b for a, b in zip(distances(scaled), distances(turned))]
    assert max(ratios) - min(ratios) < 1e-9 and ratios[0] > 1.05
    assert severe_logs(browser) == []


def test_added_poses_give_polyuam_and_uam_spline_as_uam_eval_does(browser, server):
    state = {"methods": ["polyuam", "polysam", "uam-spline"]}
    open_page(browser, server + "#" + json.dumps(state).replace(" ", ""))
    missing = browser.find_element(By.CSS_SELECTOR, 'text.missing[data-method="polyuam"]')
    assert "at least 4 poses" in missing.text
    body = browser.find_element(By.TAG_NAME, "body")
    body.send_keys("a")
    body.send_keys("a")
    settle(browser)
    poses = config(browser)["poses"]["2"]
    assert len(poses) == 5
    page = results(browser)
    for method in state["methods"]:
        line = {"method": method, "poses": poses, "times": page[method]["trail"]["times"]}
        answer = uam_eval(json.dumps(line) + "\n")[0]
        assert answer["exists"], answer
        assert largest_difference(page[method]["trail"]["frames"], answer["frames"]) < AGREEMENT
    body.send_keys("r")
    settle(browser)
    assert len(config(browser)["poses"]["2"]) == 4
    assert severe_logs(browser) == []


def test_the_view_exports_as_svg_and_png(browser, server):
    open_page(browser, server)
    svg = browser.execute_script("return window.uam.svg()")
    assert svg.startswith("<svg") and 'xmlns="http://www.w3.org/2000/svg"' in svg
    assert svg.count("<polyline") == 3 * len(config(browser)["methods"])
    png = browser.execute_async_script(
        "const done = arguments[arguments.length - 1]; window.uam.png().then(done);")
    assert png.startswith("data:image/png;base64,")
    data = base64.b64decode(png.split(",", 1)[1])
    assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 5000
    assert severe_logs(browser) == []


def test_every_real_uam_is_drawn_as_thin_trails_with_a_count(browser, server):
    # P1 is P0 turned by 100 degrees about the origin: uam-rest's frames may turn 100 degrees or
    # that plus whole turns, five real UAMs within the default bound (docs/math.md, "Every real
    # UAM"). The toggle draws the four non-default ones thinly and counts all five.
    state = {"poses": {"2": [[[0, 0], [1, 0], [0, 1]],
                             [[0, 0], [-0.17364817766693033, 0.984807753012208],
                              [-0.984807753012208, -0.17364817766693033]]]},
             "methods": ["uam-rest"], "branches": True}
    open_page(browser, server + "#" + json.dumps(state).replace(" ", ""))
    count = browser.find_element(By.CSS_SELECTOR, '.branch-count[data-method="uam-rest"]')
    assert count.get_attribute("data-count") == "5"
    trails = browser.find_elements(By.CSS_SELECTOR, 'polyline.branch-trail[data-method="uam-rest"]')
    assert len(trails) == 4 * 3  # four motions, three vertices each
    # The page's motions are those of `uam eval` with "branches": "all".
    line = json.loads(browser.execute_script("return window.uam.evalLines()").splitlines()[0])
    line["branches"] = "all"
    motions = uam_eval(json.dumps(line) + "\n")[0]["motions"]
    assert len(motions) == 5 and sum(m["default"] for m in motions) == 1
    # B turns them off.
    browser.find_element(By.TAG_NAME, "body").send_keys("b")
    settle(browser)
    assert browser.find_elements(By.CSS_SELECTOR, "polyline.branch-trail") == []
    assert severe_logs(browser) == []


def shape_points_on_screen(path_element):
    """The (x, y) pairs of a drawn path's d attribute, in order."""
    numbers = [float(v) for v in re.findall(r"-?\d+(?:\.\d+)?(?:e-?\d+)?", path_element.get_attribute("d"))]
    return list(zip(numbers[0::2], numbers[1::2]))


def test_a_loaded_shape_rides_every_shown_motion(browser, server, tmp_path):
    open_page(browser, server)
    poses = config(browser)["poses"]["2"]
    first = poses[0]
    centre = [sum(p[k] for p in first) / 3 for k in range(2)]
    size = max(abs(p[k] - centre[k]) for p in first for k in range(2))
    # A quadrilateral and a cubic curve around the first pose, in world coordinates (the SVG
    # file's y points down: (x, -y)).
    world = [[centre[0] + 0.5 * size * c, centre[1] + 0.4 * size * s]
             for c, s in [(1, 0), (0.3, 1), (-1, 0.2), (-0.2, -1)]]
    curve = [[centre[0], centre[1]], [centre[0] + size, centre[1] + size],
             [centre[0] - size, centre[1] + 0.5 * size], [centre[0] + 0.2 * size, centre[1]]]
    svg = tmp_path / "quad.svg"
    svg.write_text(
        '<svg xmlns="http://www.w3.org/2000/svg">'
        f'<polygon points="{" ".join(f"{x!r},{-y!r}" for x, y in world)}"/>'
        f'<path d="M {curve[0][0]!r} {-curve[0][1]!r} C {" ".join(f"{x!r} {-y!r}" for x, y in curve[1:])}"/>'
        "</svg>")
    fit = browser.find_element(By.ID, "shape-fit")
    if fit.is_selected():
        fit.click()  # the shape where it is given (the fit is checked below)
    browser.find_element(By.ID, "shape-file").send_keys(str(svg))
    WebDriverWait(browser, 20).until(lambda d: d.execute_script("return window.uam.shape()"))
    settle(browser)
    t = config(browser)["t"]
    view = browser.execute_script("const v = window.uam.views()[0];"
                                  "return [v.center, v.ppu, v.width, v.height];")
    (cx, cy), ppu, width, height = view
    checked = 0
    for method in config(browser)["methods"]:
        if method not in ("sam", "uam-rest", "uam-mid", "lerp", "polar", "alexa"):
            continue
        line = {"id": 1, "method": method, "times": [t],
                "poses": poses if method == "uam-mid" else [poses[0], poses[2]]}
        answer = uam_eval(json.dumps(line) + "\n")[0]
        if not answer["exists"]:
            continue
        m = carrier_2d(first, answer["frames"][0])

        drawn = browser.find_elements(By.CSS_SELECTOR, f'path.shape[data-method="{method}"]')
        assert len(drawn) == 2, method
        for element, points in zip(drawn, [world, curve]):
            on_screen = shape_points_on_screen(element)
            got = [[cx + (x - width / 2) / ppu, cy - (y - height / 2) / ppu] for x, y in on_screen]
            assert largest_difference(got, [carried_2d(m, p) for p in points]) < 0.006 / ppu, \
                method
        checked += 1
    assert checked >= 2
    # A file the reader refuses: its message (file and line) in the status, and no shape drawn.
    bad = tmp_path / "bad.svg"
    bad.write_text('<svg xmlns="http://www.w3.org/2000/svg">\n<polygon points="0,0 1,nan 0,1"/></svg>')
    browser.find_element(By.ID, "shape-file").send_keys(str(bad))
    WebDriverWait(browser, 20).until(lambda d: "bad.svg" in d.find_element(By.ID, "status").text)
    status = browser.find_element(By.ID, "status").text
    assert "line 2, <polygon>" in status, status
    assert browser.find_elements(By.CSS_SELECTOR, "path.shape") == []
    # Fitted on loading: the shape's bounding box centred on the first pose's, inside it.
    fit.click()
    browser.find_element(By.ID, "shape-file").send_keys(str(svg))
    WebDriverWait(browser, 20).until(lambda d: d.execute_script("return window.uam.shape()"))
    shape = browser.execute_script("return window.uam.shape()")
    pts = [c[i:i + 2] for path in shape["paths"] for c in path for i in range(1, len(c) - 1, 2)]
    lo = [min(p[k] for p in pts) for k in range(2)]
    hi = [max(p[k] for p in pts) for k in range(2)]
    pose_lo = [min(p[k] for p in first) for k in range(2)]
    pose_hi = [max(p[k] for p in first) for k in range(2)]
    for k in range(2):
        assert abs((lo[k] + hi[k]) - (pose_lo[k] + pose_hi[k])) < 1e-12
        assert hi[k] - lo[k] <= pose_hi[k] - pose_lo[k] + 1e-12
    assert any(abs((hi[k] - lo[k]) - (pose_hi[k] - pose_lo[k])) < 1e-12 for k in range(2))
    browser.find_element(By.ID, "shape-clear").click()
    # The refusal is an HTTP 400, which the browser logs as a failed load: that one only.
    others = [e for e in severe_logs(browser) if "/api/shape?name=bad.svg" not in e["message"]]
    assert others == []


@pytest.mark.parametrize("method,key_times", [("uam-mid", [0.0, 0.3, 1.0]),
                                               ("uam-spline", [0.0, 0.7, 1.0])])
def test_the_existence_overlay_is_drawn_at_any_key_times(browser, server, method, key_times):
    open_page(browser, server)
    # An 8 x 6 grid (the address may set it): a key-time solve per cell costs milliseconds,
    # and the sanitized build runs this test too.
    state = dict(config(browser), keyTimes=key_times, overlayMethod=method, existence=True,
                 methods=[method], existenceCells=[8, 6])
    browser.get(server + "#" + urllib.parse.quote(json.dumps(state)))
    browser.refresh()
    settle(browser)
    assert config(browser)["keyTimes"] == key_times
    ActionChains(browser).click_and_hold(vertex(browser, 1, 2)).move_by_offset(12, 8).perform()
    settle(browser)
    grid = browser.execute_script("return window.uam.existence()")
    drawn = browser.find_elements(By.CSS_SELECTOR, "#panels image.existence")
    ActionChains(browser).release().perform()
    settle(browser)
    assert grid is not None and grid["method"] == method, grid
    assert (grid["grid"]["nx"], grid["grid"]["ny"]) == (8, 6)
    assert drawn
    # The cell under the vertex agrees with `uam eval` at those key times.
    assert cell_under_vertex_agrees(browser, grid, {"method": method, "key_times": key_times})


def test_the_3d_handles_turn_about_the_view_direction_and_scale(browser, server):
    open_page(browser, server)
    browser.find_element(By.TAG_NAME, "body").send_keys("d")
    settle(browser)
    assert config(browser)["dim"] == 3
    right, up, forward = browser.execute_script(
        "const v = window.uam.views()[0]; return [v.right, v.up, v.forward];")
    dot = lambda a, b: sum(x * y for x, y in zip(a, b))
    before = config(browser)["poses"]["3"][2]
    c = centroid(before)
    ActionChains(browser).drag_and_drop_by_offset(handle(browser, "rotate", 2), 25, 20).perform()
    settle(browser)
    turned = config(browser)["poses"]["3"][2]
    # A rigid turn about the axis through the centroid towards the eye: the centroid, the
    # distances and each vertex's depth along the view direction kept.
    assert largest_difference(centroid(turned), c) < 1e-9
    assert largest_difference(distances(turned), distances(before)) < 1e-9
    for p, q in zip(before, turned):
        assert abs(dot(q, forward) - dot(p, forward)) < 1e-9
    assert largest_difference(turned, before) > 1e-3
    # Dragged to the right and down from above the centroid: clockwise on the screen.
    a = [p - x for p, x in zip(before[0], c)]
    b = [p - x for p, x in zip(turned[0], c)]
    cross = dot(a, right) * dot(b, up) - dot(a, up) * dot(b, right)
    assert cross < 0
    ActionChains(browser).drag_and_drop_by_offset(handle(browser, "scale", 2), 15, 0).perform()
    settle(browser)
    scaled = config(browser)["poses"]["3"][2]
    assert largest_difference(centroid(scaled), centroid(turned)) < 1e-9
    ratios = [x / y for x, y in zip(distances(scaled), distances(turned))]
    assert max(ratios) - min(ratios) < 1e-9 and ratios[0] > 1.05
    assert severe_logs(browser) == []


def open_with_a_triangle_shape(driver, url, tmp_path):
    """Opens the page and loads a triangle as the shape (picked in the file input); the 2D poses
    and the first of them."""
    open_page(driver, url)
    poses = config(driver)["poses"]["2"]
    svg = tmp_path / "tri.svg"
    svg.write_text('<svg xmlns="http://www.w3.org/2000/svg"><polygon points="0,0 1,0 0,-1"/></svg>')
    driver.find_element(By.ID, "shape-file").send_keys(str(svg))
    WebDriverWait(driver, 20).until(lambda d: d.execute_script("return window.uam.shape()"))
    settle(driver)
    return poses, poses[0]


def test_the_animation_download_plays_the_shape_along_each_trail(browser, server, tmp_path):
    poses, first = open_with_a_triangle_shape(browser, server, tmp_path)
    text = browser.execute_script("return window.uam.animationSvg()")
    page = results(browser)
    groups = dict((method, int(i)) for i, method in
                  re.findall(r'class="uam-carried uam-carried-(\d+)" data-method="([\w-]+)"', text))
    assert set(groups) == {m for m in config(browser)["methods"] if page[m].get("trail")}
    checked = 0
    for method, i in groups.items():
        if method not in ("sam", "uam-rest", "uam-mid"):
            continue
        block = re.search(r"@keyframes uam-motion-%d \{\n(.*?)\n\}" % i, text, re.S).group(1)
        matrices = [list(map(float, m.split(","))) for m in re.findall(r"matrix\(([^)]*)\)", block)]
        times = page[method]["trail"]["times"]
        assert len(matrices) == len(times)
        line = {"method": method, "times": times,
                "poses": poses if method == "uam-mid" else [poses[0], poses[2]]}
        frames = uam_eval(json.dumps(line) + "\n")[0]["frames"]
        for k in (0, len(times) // 3, len(times) - 1):
            want = carrier_2d(first, frames[k])
            scale = 1 + max(abs(x) for x in want)
            assert largest_difference(matrices[k], want) < 1e-9 * scale, (method, k)
        checked += 1
    assert checked >= 2
    assert severe_logs(browser) == []


def glb_parts(data):
    """The JSON chunk of a binary glTF and a reader of its float accessors (glTF 2.0, 4.4)."""
    import struct
    magic, version, length = struct.unpack_from("<III", data, 0)
    assert magic == 0x46546C67 and version == 2 and length == len(data)
    json_length, _ = struct.unpack_from("<II", data, 12)
    doc = json.loads(data[20:20 + json_length])
    bin_start = 20 + json_length + 8
    sizes = {"SCALAR": 1, "VEC3": 3, "VEC4": 4}

    def floats(accessor):
        a = doc["accessors"][accessor]
        view = doc["bufferViews"][a["bufferView"]]
        n = a["count"] * sizes[a["type"]]
        start = bin_start + view.get("byteOffset", 0) + a.get("byteOffset", 0)
        values = struct.unpack_from(f"<{n}f", data, start)
        k = sizes[a["type"]]
        return [values[i:i + k] for i in range(0, n, k)]
    return doc, floats


def trs_matrix(t, r, s):
    """The 2 x 3 (in the plane z = 0) of a node's translation, rotation (x, y, z, w) and scale."""
    x, y, z, w = r
    rot = [[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
           [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
           [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]]
    return [[rot[i][j] * s[j] for j in range(3)] + [t[i]] for i in range(3)]


def compose(a, b):
    """a b for 3 x 4 affine maps."""
    return [[sum(a[i][k] * b[k][j] for k in range(3)) + (a[i][3] if j == 3 else 0)
             for j in range(4)] for i in range(3)]


def test_the_glb_download_moves_the_shape_along_each_shown_trail(browser, server, tmp_path):
    poses, first = open_with_a_triangle_shape(browser, server, tmp_path)
    answer = browser.execute_async_script(
        "const done = arguments[0]; window.uam.animationFile('glb').then(done, "
        "(e) => done('error: ' + e.message));")
    assert answer.startswith("data:model/gltf-binary;base64,"), answer[:200]
    doc, floats = glb_parts(base64.b64decode(answer.split(",", 1)[1]))
    page = results(browser)
    shown = [m for m in config(browser)["methods"] if page[m].get("trail")]
    names = [n["name"] for n in doc["nodes"]]
    assert sorted(names) == sorted([f"motion {m}" for m in shown] +
                                   [f"shape {m}" for m in shown] + ["poses"])
    animation = doc["animations"][0]
    assert len(animation["channels"]) == 4 * len(shown)
    # uam-mid's nodes at the first and last frames: its carrier at the ends of its trail.
    outer, inner = names.index("motion uam-mid"), names.index("shape uam-mid")
    track = {}
    for c in animation["channels"]:
        if c["target"]["node"] in (outer, inner):
            sampler = animation["samplers"][c["sampler"]]
            track[(c["target"]["node"], c["target"]["path"])] = floats(sampler["output"])
    times = page["uam-mid"]["trail"]["times"]
    frames = uam_eval(json.dumps({"method": "uam-mid", "poses": poses,
                                  "times": [times[0], times[-1]]}) + "\n")[0]["frames"]
    for k, v in ((0, frames[0]), (-1, frames[1])):
        m = compose(trs_matrix(track[(outer, "translation")][k], track[(outer, "rotation")][k],
                               track[(outer, "scale")][k]),
                    trs_matrix((0, 0, 0), track[(inner, "rotation")][k], (1, 1, 1)))
        want = carrier_2d(first, v)
        scale = 1 + max(abs(x) for x in want)
        got = [m[0][0], m[1][0], m[0][1], m[1][1], m[0][3], m[1][3]]
        assert largest_difference(got, want) < 1e-5 * scale, (k, got, want)
    # The page's other formats come the same way; without a shape, the reason.
    gif = browser.execute_async_script(
        "const done = arguments[0]; window.uam.animationFile('gif').then(done, "
        "(e) => done('error: ' + e.message));")
    assert gif.startswith("data:image/gif;base64,R0lG"), gif[:100]
    browser.find_element(By.ID, "shape-clear").click()
    refused = browser.execute_async_script(
        "const done = arguments[0]; window.uam.animationFile('glb').then(() => done('written'), "
        "(e) => done('error: ' + e.message));")
    assert refused.startswith("error: ") and "shape" in refused
    assert severe_logs(browser) == []
