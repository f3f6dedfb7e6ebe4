"""`uam eval` as a co-process: each answer comes before the next line is sent.

run_eval answers lines in batches of what is already waiting; a caller that sends one line and
waits for its answer must get it (no batch may wait for more input, and the answer is flushed).
"""

import json
import os
import subprocess
import threading

UAM = os.environ["UAM_BINARY"]
LINE = {"method": "uam-mid", "poses": [[[0, 0], [1, 0], [0, 1]], [[1, 0.5], [1.5, 1.2], [0.4, 1.1]],
                                       [[2, 2], [2, 3], [1, 2]]], "times": [0.5]}


def test_each_answer_arrives_before_the_next_line_is_sent():
    eval_ = subprocess.Popen([UAM, "eval"], stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                             text=True, bufsize=1)
    timer = threading.Timer(30, eval_.kill)  # a missing answer would block readline forever
    timer.start()
    try:
        for i in range(20):
            eval_.stdin.write(json.dumps(dict(LINE, id=i)) + "\n")
            eval_.stdin.flush()
            answer = json.loads(eval_.stdout.readline())
            assert answer["id"] == i and answer["exists"]
        eval_.stdin.close()
        assert eval_.wait() == 0
    finally:
        timer.cancel()
        eval_.kill()
