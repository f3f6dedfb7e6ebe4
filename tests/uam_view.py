"""`uam view` started as a user starts it (port 0: the one it picks) and stopped with Ctrl-C, for
the suites that talk to it (tests/browser, tests/animate)."""
import contextlib
import signal
import subprocess


@contextlib.contextmanager
def serving(uam, assets):
    """Yields the server's address ("http://127.0.0.1:PORT/"); on leaving, SIGINT stops it, and
    it must exit 0 having said its last word."""
    proc = subprocess.Popen([uam, "view", "--port", "0", "--assets", assets],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    first = proc.stdout.readline()
    assert "serving http://127.0.0.1:" in first, first + proc.stderr.read()
    try:
        yield first.split("serving ")[1].split(" ")[0]
    finally:
        proc.send_signal(signal.SIGINT)
        out, err = proc.communicate(timeout=20)
    assert proc.returncode == 0, err
    assert "uam view: stopped" in out
