"""`uam animate` as a user runs it: every method in 2D and 3D gives a .glb the Khronos
glTF-Validator passes with 0 errors and 0 warnings; three.js (GLTFLoader, in headless Chromium)
moves the mesh's vertices where the motion takes them; the SVG animation, played in Chromium,
puts the path's points where the motion takes them; bad shapes exit 2 naming file and line.

The expected points need no part of `uam animate`: the shape file is read here, the motion's
vertices come from `uam eval` run on the same line, and the carrier F(t) F(t0)^-1 is built here
from those vertices (docs/animate.md).
"""
import functools
import http.server
import json
import os
import re
import shutil
import subprocess
import sys
import threading

import numpy as np
import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, os.pardir))
import headless_chromium  # noqa: E402 (tests/headless_chromium.py)

UAM = os.environ["UAM_BINARY"]
FRAMES = 25
FPS = 24.0
PROBED = [0, 6, 12, 18, 24]  # five frames of the glTF check
# float32 positions, rotations and scales, composed by three.js in doubles: a few float32
# roundings of the scale of the points.
GLTF_TOLERANCE = 4e-6
# The SVG's numbers have 12 digits and Chromium composes its matrices in floats.
SVG_TOLERANCE = 2e-5

METHODS = {  # name: poses it takes here
    "sam": 2, "uam-rest": 2, "uam-mid": 3, "lerp": 2, "polar": 2, "alexa": 2, "bisam": 3,
    "polysam": 4, "polysam-four-point": 4, "polyuam": 4, "uam-spline": 5, "jerk-rest": 2,
    "order-3": 4,
}


def world_poses(rng, dim, count):
    """A random triangle (tetrahedron) in general position and its images under random
    affinities near the identity, in world coordinates."""
    first = rng.uniform(-1, 1, size=(dim + 1, dim))
    while abs(np.linalg.det((first[1:] - first[0]).T)) < 0.2:
        first = rng.uniform(-1, 1, size=(dim + 1, dim))
    poses = [first]
    for _ in range(count - 1):
        a = np.eye(dim) + rng.uniform(-0.35, 0.35, size=(dim, dim))
        b = rng.uniform(-1, 1, size=dim)
        poses.append(poses[-1] @ a.T + b)
    return [p.tolist() for p in poses]


def eval_line(line):
    out = subprocess.run([UAM, "eval"], input=json.dumps(line) + "\n", capture_output=True,
                         text=True, check=True).stdout
    return json.loads(out)


def motion_line(method, dim, seed):
    """A line of `method` whose motion exists, on world poses drawn from `seed` on."""
    for attempt in range(50):
        rng = np.random.default_rng(seed + attempt)
        line = {"id": 1, "method": method, "poses": world_poses(rng, dim, METHODS[method]),
                "times": [0.5]}
        if eval_line(line)["exists"]:
            return line
    raise AssertionError(f"no {method} motion on 50 draws")


def homogeneous(vertices):
    v = np.asarray(vertices)
    dim = v.shape[1]
    h = np.eye(dim + 1)
    h[:dim, :dim] = (v[1:] - v[0]).T
    h[:dim, dim] = v[0]
    return h


def carriers(line, times):
    """F(t) F(t0)^-1 at `times`, from `uam eval`'s vertices."""
    answer = eval_line(dict(line, times=list(times)))
    assert answer["exists"], answer
    first = np.linalg.inv(homogeneous(line["poses"][0]))
    return [homogeneous(f) @ first for f in answer["frames"]]


def frame_times(line):
    keys = line.get("key_times", [0.0, 1.0])
    return [keys[0] + (keys[-1] - keys[0]) * k / (FRAMES - 1) for k in range(FRAMES)]


def animate(tmp_path, line, shape, out, extra=()):
    case = tmp_path / "case.jsonl"
    case.write_text(json.dumps(line) + "\n")
    return subprocess.run([UAM, "animate", "--case", str(case), "--shape", str(shape), "--out",
                           str(out), "--frames", str(FRAMES), "--fps", str(FPS), *extra],
                          capture_output=True, text=True)


def write_polygon_svg(path, points):
    """A polygon in SVG coordinates (y down): the world's (x, -y)."""
    text = " ".join(f"{x!r},{-y!r}" for x, y in points)
    path.write_text('<svg xmlns="http://www.w3.org/2000/svg"><polygon points="' + text +
                    '"/></svg>\n')


def write_obj(path, vertices, triangles):
    lines = [f"v {x!r} {y!r} {z!r}" for x, y, z in vertices]
    lines += [f"f {a + 1} {b + 1} {c + 1}" for a, b, c in triangles]
    path.write_text("\n".join(lines) + "\n")


def shape_near(line, rng, dim):
    """Points around the first pose's centroid, at its size (a shape given in world coordinates)."""
    first = np.asarray(line["poses"][0])
    centre = first.mean(axis=0)
    size = np.abs(first - centre).max()
    if dim == 2:
        angles = np.sort(rng.uniform(0, 2 * np.pi, 7))
        return centre + 0.6 * size * np.c_[np.cos(angles), np.sin(angles)]
    return centre + rng.uniform(-0.6, 0.6, size=(12, 3)) * size


TETRA_FACES = [(0, 1, 2), (0, 1, 3), (0, 2, 3), (1, 2, 3)]


def make_case(tmp_path, method, dim, seed):
    line = motion_line(method, dim, seed)
    rng = np.random.default_rng(seed)
    points = shape_near(line, rng, dim)
    if dim == 2:
        shape = tmp_path / "shape.svg"
        write_polygon_svg(shape, points)
    else:
        shape = tmp_path / "shape.obj"
        faces = [(i, (i + 1) % len(points), (i + 5) % len(points)) for i in range(len(points))]
        write_obj(shape, points, faces)
    return line, shape, points


@pytest.fixture(scope="module")
def served_dir(tmp_path_factory):
    """A folder served over HTTP (ES modules are not loaded from file: URLs): the probe page,
    the npm packages (a link) and the tests' outputs."""
    folder = tmp_path_factory.mktemp("served")
    os.symlink(os.path.join(HERE, "node_modules"), folder / "node_modules")
    shutil.copy(os.path.join(HERE, "three-probe.html"), folder)
    return folder


@pytest.fixture(scope="module")
def server(served_dir):
    class Quiet(http.server.SimpleHTTPRequestHandler):
        def log_message(self, *args):
            pass

    handler = functools.partial(Quiet, directory=str(served_dir))
    httpd = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    thread = threading.Thread(target=httpd.serve_forever, daemon=True)
    thread.start()
    yield f"http://127.0.0.1:{httpd.server_address[1]}"
    httpd.shutdown()


@pytest.fixture(scope="module")
def browser():
    driver = headless_chromium.start(800, 800)
    yield driver
    driver.quit()


def test_every_method_gives_a_valid_glb_in_2d_and_3d(tmp_path):
    files = []
    for dim in (2, 3):
        for i, method in enumerate(METHODS):
            line, shape, _ = make_case(tmp_path, method, dim, 1000 * dim + 10 * i)
            out = tmp_path / f"{method}-{dim}d.glb"
            run = animate(tmp_path, line, shape, out)
            assert run.returncode == 0, run.stderr
            files.append(str(out))
    report = subprocess.run(["node", os.path.join(HERE, "validate-gltf.mjs"), *files],
                            capture_output=True, text=True, cwd=HERE)
    assert report.returncode == 0, report.stdout + report.stderr
    assert report.stdout.count("0 errors, 0 warnings") == len(files), report.stdout


def test_the_builtin_animations_of_the_results_folder_are_valid(tmp_path):
    """What `uam experiments` writes into results/animate/ (the same code: run_animation_set)."""
    run = subprocess.run([UAM, "animate", "--builtin", str(tmp_path)], capture_output=True,
                         text=True)
    assert run.returncode == 0, run.stderr
    files = sorted(str(p) for p in tmp_path.glob("*.glb"))
    assert [os.path.basename(f) for f in files] == ["letter-s-uam-mid.glb",
                                                    "torus-uam-mid-3d.glb"]
    report = subprocess.run(["node", os.path.join(HERE, "validate-gltf.mjs"), *files],
                            capture_output=True, text=True, cwd=HERE)
    assert report.returncode == 0, report.stdout + report.stderr
    svg = (tmp_path / "letter-s-sam-uam-mid-bisam.svg").read_text()
    assert svg.count("@keyframes") == 3 and svg.count("%") >= 3 * 120


@pytest.mark.parametrize("method,dim", [("uam-mid", 3), ("sam", 3), ("polyuam", 3),
                                        ("uam-mid", 2), ("bisam", 2)])
def test_threejs_moves_the_mesh_as_the_motion(tmp_path, server, browser, served_dir, method, dim):
    line, shape, points = make_case(tmp_path, method, dim, 77 + dim)
    name = f"{method}-{dim}d.glb"
    run = animate(tmp_path, line, shape, os.path.join(served_dir, name))
    assert run.returncode == 0, run.stderr
    browser.get(server + "/three-probe.html")
    browser.execute_async_script(
        "const done = arguments[0]; (function wait() { window.probeReady ? done() : "
        "setTimeout(wait, 20); })();")
    seconds = [k / FPS for k in PROBED]
    result = browser.execute_async_script(
        "const [url, times, done] = arguments; window.probe(url, times).then(done, "
        "(e) => done({error: String(e)}));",
        name, seconds)
    assert "error" not in result, result
    assert result["duration"] == pytest.approx((FRAMES - 1) / FPS, rel=1e-6)
    times = frame_times(line)
    expected_maps = carriers(line, [times[k] for k in PROBED])
    homogeneous_points = np.c_[points, np.ones(len(points))]
    scale = max(np.abs(np.asarray(line["poses"])).max(), np.abs(points).max())
    for frame, m in zip(result["frames"], expected_maps):
        got = np.asarray(frame)
        want = (homogeneous_points @ m.T)[:, :dim]
        assert got.shape[0] == len(points)
        np.testing.assert_allclose(got[:, :dim], want, atol=GLTF_TOLERANCE * scale, rtol=0)
        if dim == 2:
            np.testing.assert_allclose(got[:, 2], 0.0, atol=GLTF_TOLERANCE * scale)


@pytest.mark.parametrize("method,dim", [("uam-mid", 3), ("polyuam", 3), ("bisam", 2)])
def test_blender_plays_the_glb_as_the_motion(tmp_path, method, dim):
    """Blender's own glTF importer (Debian's blender, run headless): the objects, one action per
    node over the frames, and at 3 frames the mesh's world vertices where the motion takes the
    shape (Blender is +Z up: its (x, y, z) is glTF's (x, z, -y))."""
    line, shape, points = make_case(tmp_path, method, dim, 610 + dim)
    out = tmp_path / f"{method}.glb"
    run = animate(tmp_path, line, shape, out)
    assert run.returncode == 0, run.stderr
    probed = [0, 11, 24]
    blender = subprocess.run(
        ["blender", "-b", "--factory-startup", "--python-exit-code", "1", "--python",
         os.path.join(HERE, "blender-probe.py"), "--", str(out), str(FPS), *map(str, probed)],
        capture_output=True, text=True, timeout=300)
    assert blender.returncode == 0, blender.stdout[-3000:] + blender.stderr[-3000:]
    answer = json.loads(blender.stdout.split("uam-probe:", 1)[1].splitlines()[0])
    assert answer["objects"] == ["motion", "poses", "shape"]
    assert answer["frame_ranges"] and all(r == [0.0, FRAMES - 1.0] for r in
                                          answer["frame_ranges"]), answer["frame_ranges"]
    times = frame_times(line)
    scale = max(np.abs(np.asarray(line["poses"])).max(), np.abs(points).max())
    for frame, m in zip(answer["frames"], carriers(line, [times[k] for k in probed])):
        got = np.asarray(frame)[:, [0, 2, 1]] * [1, 1, -1]  # Blender's (x, y, z) to glTF's
        want = (np.c_[points, np.ones(len(points))] @ m.T)[:, :dim]
        assert got.shape[0] == len(points)
        np.testing.assert_allclose(got[:, :dim], want, atol=GLTF_TOLERANCE * scale, rtol=0)
        if dim == 2:
            np.testing.assert_allclose(got[:, 2], 0.0, atol=GLTF_TOLERANCE * scale)


@pytest.mark.parametrize("method", ["uam-mid", "sam", "polysam"])
def test_the_svg_animation_plays_the_motion(tmp_path, server, browser, served_dir, method):
    line, shape, points = make_case(tmp_path, method, 2, 500)
    name = f"{method}.svg"
    run = animate(tmp_path, line, shape, os.path.join(served_dir, name))
    assert run.returncode == 0, run.stderr
    browser.get(server + "/" + name)
    text = open(os.path.join(served_dir, name)).read()
    box = [float(x) for x in re.search(r'viewBox="([^"]+)"', text).group(1).split()]
    width = float(re.search(r'<svg[^>]* width="([^"]+)"', text).group(1))
    pixels = width / box[2]
    times = frame_times(line)
    probed = [0, 9, 17]  # three frames
    expected_maps = carriers(line, [times[k] for k in probed])
    scale = max(np.abs(np.asarray(line["poses"])).max(), np.abs(points).max())
    for k, m in zip(probed, expected_maps):
        # Every animation paused at frame k's time; the path's points through its matrix to
        # the page's pixels.
        got = browser.execute_script(
            "const ms = arguments[0];"
            "document.getAnimations().forEach((a) => { a.pause(); a.currentTime = ms; });"
            "const path = document.querySelector('.uam-carried path');"
            "const m = path.getScreenCTM();"
            "const nums = path.getAttribute('d').match(/-?[0-9.]+(e-?[0-9]+)?/g).map(Number);"
            "const out = [];"
            "for (let i = 0; i + 1 < nums.length; i += 2) {"
            "  const p = new DOMPoint(nums[i], nums[i + 1]).matrixTransform(m);"
            "  out.push([p.x, p.y]); }"
            "return out;", 1000.0 * k / FPS)
        want = (np.c_[points, np.ones(len(points))] @ m.T)[:, :2]
        # World (x, y) to the page: y flipped, then the view box to pixels.
        want_pixels = np.c_[(want[:, 0] - box[0]) * pixels, (-want[:, 1] - box[1]) * pixels]
        np.testing.assert_allclose(np.asarray(got), want_pixels,
                                   atol=SVG_TOLERANCE * scale * pixels, rtol=0)


def decoded_frame(source, width, height, frame=None):
    """One frame as RGB floats, decoded by ffmpeg (a PNG, or frame `frame` of a video)."""
    select = [] if frame is None else ["-vf", f"select=eq(n\\,{frame})", "-vframes", "1"]
    out = subprocess.run(["ffmpeg", "-v", "error", "-i", str(source), *select, "-f", "rawvideo",
                          "-pix_fmt", "rgb24", "-"], capture_output=True, check=True).stdout
    return np.frombuffer(out, np.uint8).reshape(height, width, 3).astype(float)


@pytest.mark.parametrize("extension", [".gif", ".mp4"])
def test_the_video_has_its_frames_and_duration_and_draws_the_cairo_frame(tmp_path, extension):
    line, shape, _ = make_case(tmp_path, "uam-mid", 2, 900)
    case = tmp_path / "case.jsonl"
    case.write_text(json.dumps(line) + "\n")
    common = [UAM, "animate", "--case", str(case), "--shape", str(shape), "--frames", "50",
              "--fps", "25"]  # 4 hundredths of a second a frame: exact in a GIF's delays
    video = tmp_path / ("motion" + extension)
    run = subprocess.run([*common, "--out", str(video)], capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    assert "frame 50 of 50" in run.stderr  # progress
    probe = json.loads(subprocess.run(
        ["ffprobe", "-v", "error", "-count_frames", "-show_entries",
         "stream=nb_read_frames,width,height", "-show_entries", "format=duration", "-of", "json",
         str(video)], capture_output=True, text=True, check=True).stdout)
    stream = probe["streams"][0]
    assert int(stream["nb_read_frames"]) == 50
    assert float(probe["format"]["duration"]) == pytest.approx(50 / 25, abs=1e-3)
    width, height = int(stream["width"]), int(stream["height"])
    # Frame 20 of the video against the cairo drawing of the same t (uam animate --frame 20):
    # the same picture up to the encoder's loss, far nearer than the drawing 15 frames on.
    stills = {}
    for k in (20, 35):
        still = tmp_path / f"frame-{k}.png"
        run = subprocess.run([*common, "--out", str(still), "--frame", str(k)], capture_output=True,
                             text=True)
        assert run.returncode == 0, run.stderr
        stills[k] = decoded_frame(still, width, height)
    frame = decoded_frame(video, width, height, 20)
    same = np.abs(frame - stills[20]).mean()
    other = np.abs(frame - stills[35]).mean()
    assert same < 1.0 and other > 4 * same, (same, other)


def test_a_video_of_a_3d_shape_exits_2(tmp_path):
    line, shape, _ = make_case(tmp_path, "sam", 3, 5)
    run = animate(tmp_path, line, shape, tmp_path / "out.mp4")
    assert run.returncode == 2 and "2D" in run.stderr and ".glb" in run.stderr, run.stderr
    assert not (tmp_path / "out.mp4").exists()


BAD_SHAPES = {
    "missing.svg": (None, "no such file"),
    "empty.svg": ("", "empty"),
    "malformed.svg": ("<svg xmlns='http://www.w3.org/2000/svg'>\n<path d='M 0 0 L 1 1'>\n",
                      "line 2: malformed XML"),  # where pugixml finds the unclosed <path>
    "nan.svg": ("<svg xmlns='http://www.w3.org/2000/svg'>\n\n<polygon points='0,0 1,nan 0,1'/>"
                "</svg>", "line 3, <polygon>"),
    "arc.svg": ("<svg xmlns='http://www.w3.org/2000/svg'><path d='M0 0 A 1 1 0 0 1 2 2'/></svg>",
                "arcs"),
    "nopaths.svg": ("<svg xmlns='http://www.w3.org/2000/svg'><title>x</title></svg>", "no path"),
    "inf.obj": ("v 0 0 0\nv 1 0 0\nv 0 1e999 0\nf 1 2 3\n", "line 3"),
    "text.obj": ("v 0 0 0\nv 1 x 0\nv 0 1 0\nf 1 2 3\n", "line 2"),
    "index.obj": ("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n", "vertex"),
    "faceless.obj": ("v 0 0 0\nv 1 0 0\nv 0 1 0\n", "no faces"),
    "shape.stl": ("solid x\n", "unknown shape format"),
    "double.ply": ("ply\nformat ascii 1.0\nelement vertex 3\nproperty double x\n"
                   "property double y\nproperty double z\nelement face 1\n"
                   "property list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n"
                   "3 0 1 2\n", "line 4: the vertex coordinate x is stored as double"),
    "notply.ply": ("v 0 0 0\n", "line 1: not a PLY file"),
}


@pytest.mark.parametrize("name", sorted(BAD_SHAPES))
def test_a_bad_shape_exits_2_naming_the_file_and_where(tmp_path, name):
    text, words = BAD_SHAPES[name]
    shape = tmp_path / name
    if text is not None:
        shape.write_text(text)
    dim = 3 if name.endswith((".obj", ".ply", ".stl")) else 2
    line = motion_line("sam", dim, 5)
    run = animate(tmp_path, line, shape, tmp_path / "out.glb")
    assert run.returncode == 2, run.stdout + run.stderr
    assert str(shape) in run.stderr and words in run.stderr, run.stderr
    assert not (tmp_path / "out.glb").exists()


def test_a_million_vertex_mesh_is_refused_at_the_documented_limit(tmp_path):
    shape = tmp_path / "scan.obj"
    with open(shape, "w") as f:
        for i in range(1_000_000):
            f.write(f"v {i % 1000} {i // 1000} 0\n")
        f.write("f 1 2 3\n")
    run = animate(tmp_path, motion_line("sam", 3, 5), shape, tmp_path / "out.glb")
    assert run.returncode == 2, run.stderr
    assert "more than 500000 vertices" in run.stderr and "docs/animate.md" in run.stderr


def test_a_shape_of_the_wrong_dimension_and_a_bad_output_exit_2(tmp_path):
    svg = tmp_path / "s.svg"
    write_polygon_svg(svg, [(0, 0), (1, 0), (0, 1)])
    run = animate(tmp_path, motion_line("sam", 3, 5), svg, tmp_path / "out.glb")
    assert run.returncode == 2 and "2D" in run.stderr and "3D" in run.stderr, run.stderr
    run = animate(tmp_path, motion_line("sam", 2, 5), svg, tmp_path / "out.bmp")
    assert run.returncode == 2 and ".svg" in run.stderr, run.stderr
