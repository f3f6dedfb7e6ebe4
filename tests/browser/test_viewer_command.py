"""`uam view` as a command: the URL it prints, a port already taken, SIGTERM."""
import os
import signal
import subprocess
import urllib.request

UAM = os.environ["UAM_BINARY"]
ASSETS = os.environ["UAM_VIEWER_ASSETS"]


def start(*args):
    proc = subprocess.Popen([UAM, "view", "--assets", ASSETS, *args],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    first = proc.stdout.readline()
    return proc, first


def test_a_taken_port_is_a_clear_error_with_a_nonzero_exit():
    first_server, line = start("--port", "0")
    try:
        url = line.split("serving ")[1].split(" ")[0]
        port = url.rstrip("/").rsplit(":", 1)[1]
        assert url.startswith("http://127.0.0.1:")
        with urllib.request.urlopen(url + "api/methods", timeout=10) as response:
            assert response.status == 200
        second = subprocess.run([UAM, "view", "--assets", ASSETS, "--port", port],
                                capture_output=True, text=True, timeout=20)
        assert second.returncode == 2
        assert f"cannot listen on 127.0.0.1:{port}" in second.stderr
    finally:
        first_server.send_signal(signal.SIGTERM)
        out, _ = first_server.communicate(timeout=20)
    assert first_server.returncode == 0
    assert "uam view: stopped" in out


def test_missing_assets_and_bad_ports_are_usage_errors():
    for args in (["--port", "70000"], ["--assets", "/nonexistent-folder"]):
        run = subprocess.run([UAM, "view", *args], capture_output=True, text=True, timeout=20)
        assert run.returncode == 2, args
    empty = subprocess.run([UAM, "view", "--assets", "/"], capture_output=True, text=True,
                           timeout=20)
    assert empty.returncode == 2
    assert "holds no index.html" in empty.stderr
