"""The viewer's animation download (POST /api/animate, the "animation" button) as a client
sends it to `uam view` started as a user starts it: one motion gives the very bytes `uam animate`
writes for the same line; several give one file the Khronos validator passes, in which three.js
moves each motion's mesh where that motion takes it (the carriers built here from `uam eval`'s
vertices); a video has a frame per asked frame; bad requests get 400 with the reason.
"""
import json
import os
import subprocess
import urllib.error
import urllib.request
import uuid

import numpy as np
import pytest

from test_animate import (FPS, GLTF_TOLERANCE, HERE, UAM, browser, carriers,  # noqa: F401
                          make_case, served_dir, server)
import uam_view  # noqa: E402 (tests/uam_view.py: test_animate puts tests/ on the path)

ASSETS = os.environ.get("UAM_VIEWER_ASSETS",
                        os.path.join(HERE, os.pardir, os.pardir, "viewer", "assets"))
FRAMES = 25


@pytest.fixture(scope="module")
def viewer():
    with uam_view.serving(UAM, ASSETS) as url:
        yield url


def post_animation(url, request, shape_bytes, shape_name):
    """POST /api/animate as the page's FormData: the parts "request" and "shape"."""
    boundary = uuid.uuid4().hex
    parts = []
    for name, filename, kind, data in [
            ("request", "request.json", "application/json", json.dumps(request).encode()),
            ("shape", shape_name, "application/octet-stream", shape_bytes)]:
        parts.append((f'--{boundary}\r\nContent-Disposition: form-data; name="{name}"; '
                      f'filename="{filename}"\r\nContent-Type: {kind}\r\n\r\n').encode() + data +
                     b"\r\n")
    body = b"".join(parts) + f"--{boundary}--\r\n".encode()
    req = urllib.request.Request(url + "api/animate", data=body, method="POST", headers={
        "Content-Type": f"multipart/form-data; boundary={boundary}"})
    try:
        with urllib.request.urlopen(req, timeout=60) as response:
            return response.status, response.headers["Content-Type"], response.read()
    except urllib.error.HTTPError as e:
        return e.code, e.headers["Content-Type"], e.read()


@pytest.mark.parametrize("method,dim", [("uam-mid", 2), ("uam-mid", 3), ("polyuam", 3)])
def test_one_motion_gives_the_bytes_uam_animate_writes(tmp_path, viewer, method, dim):
    line, shape, _ = make_case(tmp_path, method, dim, 300 + dim)
    request = {"lines": [line], "format": "glb", "frames": FRAMES, "fps": FPS,
               "ranges": [[-0.25, 1.25]], "fit": True}
    status, kind, body = post_animation(viewer, request, shape.read_bytes(), shape.name)
    assert status == 200 and kind == "model/gltf-binary", body[:300]
    case = tmp_path / "case.jsonl"
    case.write_text(json.dumps(line) + "\n")
    out = tmp_path / "cli.glb"
    run = subprocess.run([UAM, "animate", "--case", str(case), "--shape", str(shape), "--out",
                          str(out), "--frames", str(FRAMES), "--fps", str(FPS), "--from", "-0.25",
                          "--to", "1.25", "--fit"], capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    assert body == out.read_bytes()


def test_several_motions_play_together_each_as_its_motion(tmp_path, viewer, server, browser,
                                                          served_dir):
    line, shape, points = make_case(tmp_path, "uam-mid", 3, 41)
    first, last = line["poses"][0], line["poses"][-1]
    lines = [line, dict(line, method="sam", poses=[first, last]),
             dict(line, method="lerp", poses=[first, last])]
    request = {"lines": lines, "format": "glb", "frames": FRAMES, "fps": FPS}
    status, _, body = post_animation(viewer, request, shape.read_bytes(), shape.name)
    assert status == 200, body[:300]
    glb = os.path.join(served_dir, "viewer-three.glb")
    with open(glb, "wb") as f:
        f.write(body)
    report = subprocess.run(["node", os.path.join(HERE, "validate-gltf.mjs"), glb],
                            capture_output=True, text=True, cwd=HERE)
    assert report.returncode == 0, report.stdout + report.stderr
    browser.get(server + "/three-probe.html")
    browser.execute_async_script(
        "const done = arguments[0]; (function wait() { window.probeReady ? done() : "
        "setTimeout(wait, 20); })();")
    probed = [0, 8, 17, 24]
    times = [k / (FRAMES - 1) for k in probed]
    scale = max(np.abs(np.asarray(line["poses"])).max(), np.abs(points).max())
    moved = []
    for each in lines:
        result = browser.execute_async_script(
            "const [url, times, name, done] = arguments; window.probe(url, times, name).then("
            "done, (e) => done({error: String(e)}));",
            "viewer-three.glb", [k / FPS for k in probed], "shape " + each["method"])
        assert "error" not in result, result
        want_maps = carriers(each, times)
        for frame, m in zip(result["frames"], want_maps):
            want = (np.c_[points, np.ones(len(points))] @ m.T)[:, :3]
            np.testing.assert_allclose(np.asarray(frame), want, atol=GLTF_TOLERANCE * scale,
                                       rtol=0)
        moved.append(np.asarray(result["frames"][1]))
    # Three different motions: the meshes part between the poses.
    assert np.abs(moved[0] - moved[1]).max() > 100 * GLTF_TOLERANCE * scale


def test_a_video_of_two_motions_has_each_frame(tmp_path, viewer):
    line, shape, _ = make_case(tmp_path, "uam-mid", 2, 77)
    lines = [line, dict(line, method="sam", poses=[line["poses"][0], line["poses"][-1]])]
    request = {"lines": lines, "format": "mp4", "frames": 40, "fps": 20}
    status, kind, body = post_animation(viewer, request, shape.read_bytes(), shape.name)
    assert status == 200 and kind == "video/mp4", body[:300]
    video = tmp_path / "two.mp4"
    video.write_bytes(body)
    probe = json.loads(subprocess.run(
        ["ffprobe", "-v", "error", "-count_frames", "-show_entries", "stream=nb_read_frames",
         "-show_entries", "format=duration", "-of", "json", str(video)],
        capture_output=True, text=True, check=True).stdout)
    assert int(probe["streams"][0]["nb_read_frames"]) == 40
    assert float(probe["format"]["duration"]) == pytest.approx(2.0, abs=1e-3)


@pytest.mark.parametrize("change,shape_name,words", [
    ({"format": "avi"}, "shape.svg", "format"),
    ({"frames": 1}, "shape.svg", "frames"),
    ({"frames": 100000}, "shape.svg", "frames"),
    ({"lines": []}, "shape.svg", "lines"),
    ({"ranges": [[1, 0]]}, "shape.svg", "range"),
    ({"format": "glb"}, "shape.obj", "3D"),
    ({"format": "mp4"}, "shape.txt", "unknown shape format"),
])
def test_a_bad_request_gets_400_with_the_reason(tmp_path, viewer, change, shape_name, words):
    line, shape, _ = make_case(tmp_path, "uam-mid", 2, 12)
    request = dict({"lines": [line], "format": "glb", "frames": 10}, **change)
    data = shape.read_bytes() if shape_name == "shape.svg" else b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"
    status, kind, body = post_animation(viewer, request, data, shape_name)
    assert status == 400 and kind == "application/json", (status, body[:300])
    answer = json.loads(body)
    assert answer["reason"] == "invalid-input" and words in answer["message"], answer


def test_a_request_that_is_not_a_form_gets_400(viewer):
    req = urllib.request.Request(viewer + "api/animate", data=b"{}", method="POST",
                                 headers={"Content-Type": "application/json"})
    with pytest.raises(urllib.error.HTTPError) as e:
        urllib.request.urlopen(req, timeout=20)
    assert e.value.code == 400 and b"multipart" in e.value.read()
