"""The Python module against `uam eval`, the contract it mirrors.

Run by ctest (Python.Module): PYTHONPATH holds build/python, UAM_BINARY is the `uam` command and
UAM_GOLDEN the golden cases' folder. Every comparison with `uam eval` is exact: eval prints 17
significant digits, which read back to the same double.
"""

import json
import os
import subprocess
import threading

import numpy as np
import pytest

import uam

UAM = os.environ["UAM_BINARY"]
GOLDEN = os.environ["UAM_GOLDEN"]
TIMES = [0.0, 0.2, 0.5, 0.8, 1.0]


def run_eval(cases):
    """Each case {"method", "poses", "times"[, "solver"]} answered by `uam eval`, in order."""
    lines = "".join(json.dumps(dict(c, id=i)) + "\n" for i, c in enumerate(cases))
    out = subprocess.run([UAM, "eval"], input=lines, capture_output=True, text=True).stdout
    answers = [json.loads(line) for line in out.splitlines()]
    assert [a["id"] for a in answers] == list(range(len(cases)))
    return answers


def random_affine(rng, d, spread):
    """A map x -> M x + b in world coordinates: I plus a random matrix, any direction."""
    return np.eye(d) + spread * rng.standard_normal((d, d)), rng.standard_normal(d)


def random_poses(rng, d, count):
    """A random simplex moved by random affine maps: general position, world coordinates. The
    first is the unit simplex perturbed, so that its frame has a real log (alexa needs one)."""
    unit = np.vstack([np.zeros(d), np.eye(d)])
    p0 = unit + 0.3 * rng.standard_normal((d + 1, d)) + rng.standard_normal(d)
    poses = [p0]
    for _ in range(count - 1):
        m, b = random_affine(rng, d, 0.6)
        poses.append(p0 @ m.T + b)
    return np.array(poses)


def pose_count(method):
    low, high = uam.METHODS[method]
    return low if high is not None else max(low, 4)


def random_cases(seed, per_method):
    rng = np.random.default_rng(seed)
    cases = []
    for method in uam.METHODS:
        for i in range(per_method):
            d = 2 + i % 2
            poses = random_poses(rng, d, pose_count(method))
            case = {"method": method, "poses": poses.tolist(), "times": TIMES}
            if method == "order-n-rest":
                case["order"] = 1 + i % 6
            cases.append(case)
    for method in ("sam", "uam-rest", "uam-mid"):  # the general path, in 2D, 3D and 4D
        for d in (2, 3, 4):
            poses = random_poses(rng, d, 3 if method == "uam-mid" else 2)
            cases.append(
                {"method": method, "solver": "matfun", "poses": poses.tolist(), "times": TIMES}
            )
    return cases


EXCEPTION_OF = {
    "no-real-solution": uam.NoRealSolution,
    "degenerate-pose": uam.DegeneratePose,
    "invalid-input": uam.InvalidInput,
    "ill-conditioned": uam.IllConditioned,
    "not-found": uam.NotFound,
}


def check_against_eval(case, answer):
    """The module's motion (or exception) is `uam eval`'s answer, bit for bit."""
    solver = case.get("solver", "closed-form")
    keys = case.get("key_times")
    order = case.get("order", 0)
    if answer["exists"]:
        motion = uam.solve(
            case["method"], np.array(case["poses"]), solver=solver, key_times=keys, order=order
        )
        ours = motion.vertices(np.array(case["times"]))
        assert np.array_equal(ours, np.array(answer["frames"])), case
    else:
        with pytest.raises(EXCEPTION_OF[answer["reason"]]) as raised:
            motion = uam.solve(
                case["method"],
                np.array(case["poses"]),
                solver=solver,
                key_times=keys,
                order=order,
            )
            motion.vertices(np.array(case["times"]))
        assert str(raised.value) == answer["message"], case


def test_version():
    assert uam.__version__.count(".") == 2
    # `uam --version` reports the same version (both from project(uam VERSION) in CMake).
    out = subprocess.run([UAM, "--version"], capture_output=True, text=True)
    assert out.returncode == 0 and out.stdout.strip() == "uam " + uam.__version__


def test_golden_cases_agree_with_uam_eval_to_the_last_bit():
    cases = []
    with open(os.path.join(GOLDEN, "cases.jsonl")) as f:
        for line in f:
            c = json.loads(line)
            cases.append({"method": c["method"], "poses": c["poses"], "times": c["times"]})
    answers = run_eval(cases)
    assert sum(a["exists"] for a in answers) > len(cases) // 2
    for case, answer in zip(cases, answers):
        check_against_eval(case, answer)


def test_random_cases_of_every_method_agree_with_uam_eval():
    cases = random_cases(seed=20261217, per_method=12)
    answers = run_eval(cases)
    seen = {c["method"] for c, a in zip(cases, answers) if a["exists"]}
    assert seen == set(uam.METHODS)
    for case, answer in zip(cases, answers):
        check_against_eval(case, answer)


def test_order_n_motions_meet_their_constant_nth_derivative():
    rng = np.random.default_rng(5)
    poses = random_poses(rng, 2, 2)
    jerk = uam.solve("jerk-rest", poses)
    three = uam.solve("order-n-rest", poses, order=3)
    t = np.linspace(-0.5, 1.5, 9)
    assert np.array_equal(jerk.vertices(t), three.vertices(t))
    assert np.allclose(three.vertices(np.array([0.0, 1.0])), poses, atol=1e-12)
    assert three.M.shape == (3, 3)
    assert np.allclose(uam.solve("order-n-rest", poses, order=2).M, uam.solve("uam-rest", poses).K)
    with pytest.raises(uam.InvalidInput):
        uam.solve("order-n-rest", poses)
    with pytest.raises(uam.InvalidInput):
        uam.solve("sam", poses).M
    status, _ = uam.solve_many("order-n-rest", np.array([poses, poses]), order=4)
    assert list(status) == [0, 0]


def test_failures_raise_the_reason_of_uam_eval():
    p0 = np.array([[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]])
    half_turn = -p0
    flat = np.array([[0.0, 0.0], [1.0, 1.0], [2.0, 2.0]])
    cases = [
        {"method": "sam", "poses": [p0.tolist(), half_turn.tolist()], "times": [0.5]},
        {"method": "uam-rest", "poses": [p0.tolist(), flat.tolist()], "times": [0.5]},
        {"method": "uam-mid", "poses": [p0.tolist()] * 2, "times": [0.5]},
    ]
    answers = run_eval(cases)
    assert [a["reason"] for a in answers] == ["no-real-solution", "degenerate-pose", "invalid-input"]
    for case, answer in zip(cases, answers):
        check_against_eval(case, answer)
    assert issubclass(uam.NoRealSolution, uam.Error)


def test_solve_all_lists_the_motions_of_uam_eval_with_every_branch():
    """uam.solve_all is "branches": "all" of `uam eval`: the same motions, measures and default,
    bit for bit; the default is uam.solve's motion; no-real-solution only where proved."""
    rng = np.random.default_rng(29)
    cases = []
    for method in ("uam-rest", "uam-mid"):
        for i in range(6):
            d = 2 + i % 2
            poses = random_poses(rng, d, 3 if method == "uam-mid" else 2)
            cases.append({"method": method, "poses": poses.tolist(), "times": TIMES,
                          "branches": "all"})
    answers = run_eval(cases)
    listed = 0
    for case, answer in zip(cases, answers):
        poses = np.array(case["poses"])
        if not answer["exists"]:
            with pytest.raises(EXCEPTION_OF[answer["reason"]]):
                uam.solve_all(case["method"], poses)
            continue
        ours = uam.solve_all(case["method"], poses)
        assert ours["complete"] == answer["complete"]
        assert len(ours["motions"]) == len(answer["motions"])
        for mine, theirs in zip(ours["motions"], answer["motions"]):
            assert np.array_equal(mine["motion"].vertices(np.array(TIMES)), np.array(theirs["frames"]))
            assert mine["measure"] == theirs["measure"]
            assert mine["default"] == theirs["default"]
            if mine["default"]:
                assert np.array_equal(mine["motion"].vertices(np.array(TIMES)),
                                      uam.solve(case["method"], poses).vertices(np.array(TIMES)))
        listed += len(ours["motions"])
    assert listed >= len(cases)
    # The stretched half turn diag(-2, -0.5) has no real UAM on any branch.
    p0 = np.array([[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]])
    with pytest.raises(uam.NoRealSolution):
        uam.solve_all("uam-rest", np.array([p0, p0 * np.array([-2.0, -0.5])]))
    with pytest.raises(uam.InvalidInput):
        uam.solve_all("sam", np.array([p0, p0]))
    assert issubclass(uam.NotFound, uam.Error)


def test_motion_derivatives_meet_central_differences():
    rng = np.random.default_rng(5)
    poses = random_poses(rng, 3, 3)
    motion = uam.solve("uam-mid", poses)
    h = 1e-4
    for t in (0.3, 0.7):
        v = (motion.vertices(t + h) - motion.vertices(t - h)) / (2 * h)
        a = (motion.vertices(t + h) - 2 * motion.vertices(t) + motion.vertices(t - h)) / h**2
        assert np.abs(motion.velocity(t) - v).max() < 1e-6
        assert np.abs(motion.acceleration(t) - a).max() < 1e-4
    assert motion.K.shape == (4, 4) and motion.V.shape == (4, 4)
    frames = motion.frames(5)
    assert frames.shape == (5, 4, 4)
    assert np.array_equal(frames[-1], motion.frame(1.0))


@pytest.mark.parametrize(
    "method,d,keys",
    [("sam", 2, None), ("uam-rest", 3, None), ("uam-mid", 2, None), ("uam-mid", 3, [0.0, 0.3, 1.0]),
     ("bisam", 2, None)])
def test_frames_equal_frame_at_each_time(method, d, keys):
    """frames(n) (by the recurrences for the closed forms, frame(t) each for the others) against
    frame(t_i) one by one: within 1e-12 of the poses' scale, the ends exact."""
    rng = np.random.default_rng(24)
    poses = random_poses(rng, d, pose_count(method))
    motion = uam.solve(method, poses, key_times=keys)
    n = 1500
    frames = motion.frames(n)
    assert frames.shape == (n, d + 1, d + 1)
    one_by_one = motion.frame(np.linspace(0.0, 1.0, n))
    scale = max(1.0, np.abs(poses).max())
    assert np.abs(frames - one_by_one).max() < 1e-12 * scale
    assert np.array_equal(frames[0], motion.frame(0.0))
    assert np.array_equal(frames[-1], motion.frame(1.0))


def test_batch_calls_equal_the_loop_of_single_calls():
    rng = np.random.default_rng(11)
    batch = np.array([random_poses(rng, 2, 3) for _ in range(200)])
    batch[7] = batch[7][0]  # three identical poses: the motion stands still
    batch[9, 1] = [[0, 0], [1, 1], [2, 2]]  # a degenerate middle pose
    times = np.linspace(-0.5, 1.5, 9)
    status, motions = uam.solve_many("uam-mid", batch)
    status_v, vertices = uam.vertices_many("uam-mid", batch, times)
    assert status.shape == (200,) and vertices.shape == (200, 9, 3, 2)
    assert uam.STATUS_NAMES[status[9]] == "degenerate-pose"
    for i in range(200):
        try:
            single = uam.solve("uam-mid", batch[i]).vertices(times)
            assert status[i] == status_v[i] == 0
            assert motions[i] is not None
            assert np.array_equal(motions[i].vertices(times), single)
            assert np.array_equal(vertices[i], single)
        except uam.Error as e:
            assert type(e) is EXCEPTION_OF[uam.STATUS_NAMES[status[i]]]
            assert motions[i] is None and np.isnan(vertices[i]).all()


def test_batch_calls_are_safe_from_several_python_threads():
    rng = np.random.default_rng(13)
    batch = np.array([random_poses(rng, 3, 2) for _ in range(2000)])
    times = np.linspace(0, 1, 5)
    expected = uam.vertices_many("sam", batch, times, threads=1)
    results = [None] * 4

    def work(k):
        results[k] = uam.vertices_many("sam", batch, times, threads=2)

    threads = [threading.Thread(target=work, args=(k,)) for k in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for status, vertices in results:
        assert np.array_equal(status, expected[0])
        assert np.array_equal(vertices, expected[1], equal_nan=True)


@pytest.mark.parametrize(
    "poses, words",
    [
        (np.zeros((2, 3)), "shape"),
        (np.zeros((2, 3, 3)), "D+1 points"),
        (np.zeros((2, 5, 4)), "D = 2 or 3"),
        (np.array([[["a", "b"]] * 3] * 2), "real numbers"),
        (np.full((2, 3, 2), np.nan), "not finite"),
        (np.array([[[0, 0], [1, 0], [0, np.inf]]] * 2), "not finite"),
        ("poses", "real numbers"),
        (np.zeros((2, 3, 2), dtype=complex), "real numbers"),
        (np.zeros((3, 3, 2)), "takes 2"),
    ],
)
def test_bad_arrays_raise_invalid_input(poses, words):
    with pytest.raises(uam.InvalidInput) as raised:
        uam.solve("sam", poses)
    assert words in str(raised.value)


def test_bad_arguments_raise_invalid_input():
    poses = random_poses(np.random.default_rng(1), 2, 2)
    with pytest.raises(uam.InvalidInput):
        uam.solve("no-such-method", poses)
    with pytest.raises(uam.InvalidInput):
        uam.solve("sam", poses, solver="magic")
    with pytest.raises(uam.InvalidInput):
        uam.solve("sam", poses).vertices(np.nan)
    with pytest.raises(uam.InvalidInput):
        uam.solve_many("sam", poses)  # one configuration is not a batch
    with pytest.raises(uam.InvalidInput):
        uam.vertices_many("sam", poses[None], [[0.5]])
    with pytest.raises(uam.InvalidInput):
        uam.solve("sam", poses).frames(1)


def random_key_times(rng, count):
    """Increasing key times anywhere on the line, unevenly spaced."""
    start = rng.uniform(-3, 3)
    return list(np.cumsum(np.concatenate([[start], rng.uniform(0.2, 2.0, count - 1)])))


def test_key_time_cases_agree_with_uam_eval_to_the_last_bit():
    rng = np.random.default_rng(20261222)
    cases = []
    for i in range(16):
        d = 2 + i % 2
        keys = random_key_times(rng, 3)
        times = list(np.linspace(keys[0] - 0.5, keys[-1] + 0.5, 7))
        poses = random_poses(rng, d, 3).tolist()
        cases.append({"method": "uam-mid", "poses": poses, "key_times": keys, "times": times})
        poses5 = random_poses(rng, d, 5).tolist()
        keys5 = random_key_times(rng, 5)
        cases.append({"method": "uam-spline", "poses": poses5, "key_times": keys5, "times": times})
    answers = run_eval(cases)
    assert sum(a["exists"] for a in answers) >= len(cases) // 2
    for case, answer in zip(cases, answers):
        check_against_eval(case, answer)


def test_key_times_meet_the_poses_in_their_own_clock():
    rng = np.random.default_rng(5)
    for _ in range(10):
        poses = random_poses(rng, 3, 3)
        keys = random_key_times(rng, 3)
        try:
            motion = uam.solve("uam-mid", poses, key_times=keys)
        except uam.Error:
            continue
        assert motion.key_times == keys and motion.knots == [keys[0], keys[-1]]
        scale = np.abs(poses).max()
        for pose, t in zip(poses, keys):
            assert np.abs(motion.vertices(t) - pose).max() <= 1e-9 * scale
        # K in the key times' clock: F'' = F K by the closed form's own derivatives.
        t = 0.5 * (keys[0] + keys[2])
        f, k = motion.frame(t), motion.K
        acc = motion.acceleration(t)
        h = 1e-3 * (keys[2] - keys[0])
        differenced = (motion.vertices(t + h) - 2 * motion.vertices(t) + motion.vertices(t - h)) / h**2
        assert np.abs(differenced - acc).max() <= 1e-4 * max(1.0, np.abs(acc).max())
        local = np.linalg.solve(f, _frame_of_vertices(acc, derivative=True))
        assert np.abs(local - k).max() <= 1e-8 * max(1.0, np.abs(k).max())


def _frame_of_vertices(v, derivative):
    """The homogeneous (D+1) x (D+1) matrix of vertices (D+1, D): edges and first vertex."""
    d = v.shape[-1]
    f = np.zeros((d + 1, d + 1))
    f[:d, d] = v[0]
    for i in range(d):
        f[:d, i] = v[i + 1] - v[0]
    f[d, d] = 0.0 if derivative else 1.0
    return f


def test_solve_all_at_key_times_lists_what_uam_eval_lists():
    rng = np.random.default_rng(8)
    poses = random_poses(rng, 2, 3)
    keys = [0.0, 0.3, 1.0]
    times = [0.0, 0.3, 0.65, 1.0]
    line = {"method": "uam-mid", "poses": poses.tolist(), "key_times": keys, "times": times,
            "branches": "all"}
    (answer,) = run_eval([line])
    assert answer["exists"]
    ours = uam.solve_all("uam-mid", poses, key_times=keys)
    assert ours["complete"] == answer["complete"]
    assert len(ours["motions"]) == len(answer["motions"]) >= 1
    for mine, theirs in zip(ours["motions"], answer["motions"]):
        assert np.array_equal(mine["motion"].vertices(np.array(times)), np.array(theirs["frames"]))
        assert mine["default"] == theirs["default"]


def test_batches_take_key_times_and_equal_single_calls():
    rng = np.random.default_rng(12)
    batch = np.array([random_poses(rng, 2, 3) for _ in range(20)])
    keys = [1.0, 1.7, 3.0]
    times = np.linspace(0.5, 3.5, 5)
    status, vertices = uam.vertices_many("uam-mid", batch, times, key_times=keys)
    status_m, motions = uam.solve_many("uam-mid", batch, key_times=keys)
    assert (status == status_m).all() and (status == 0).sum() >= 10
    for i in range(20):
        if status[i] == 0:
            single = uam.solve("uam-mid", batch[i], key_times=keys).vertices(times)
            assert np.array_equal(vertices[i], single)
            assert np.array_equal(motions[i].vertices(times), single)
        else:
            assert np.isnan(vertices[i]).all() and motions[i] is None


def test_repr_names_the_method_dimension_and_poses():
    poses = np.array([[[0, 0], [1, 0], [0, 1]], [[1, 1], [2, 1.5], [0.5, 2]]], dtype=float)
    text = repr(uam.solve("sam", poses))
    assert text.startswith("uam.Motion(method='sam', D=2, poses=[[(0, 0), (1, 0), (0, 1)]")
    assert "(0.5, 2)" in text
    keyed = repr(uam.solve("uam-spline", poses, key_times=[2.0, 5.0]))
    assert keyed.endswith("key_times=[2, 5])")
    assert np.array_equal(uam.solve("sam", poses).poses, poses)


def test_measures_are_those_of_a_steady_motion_for_a_sam():
    poses = np.array([[[0, 0], [1, 0], [0, 1]], [[1, 1], [2, 1.5], [0.5, 2]]], dtype=float)
    m = uam.solve("sam", poses).measures(samples=50)
    assert m["analytic_derivatives"] is True
    assert m["unsteadiness_max"] < 1e-12  # W' = 0 exactly for a SAM
    assert len(m["vertices"]) == 3
    with pytest.raises(uam.InvalidInput):
        uam.solve("sam", poses, solver="matfun").measures()


def test_help_covers_every_function():
    public = [n for n in dir(uam) if not n.startswith("_")]
    for name in ("solve", "solve_all", "solve_many", "vertices_many", "Motion"):
        assert name in public
        assert len(getattr(uam, name).__doc__ or "") > 40, name
    for name in ("vertices", "velocity", "acceleration", "frame", "frames", "measures"):
        assert len(getattr(uam.Motion, name).__doc__ or "") > 20, name
    assert "key_times" in uam.solve.__doc__


def test_type_stubs_name_every_public_function_and_method():
    """uam.pyi (installed beside the module) declares what the module has, and nothing else."""
    import ast

    stub_path = os.path.join(os.path.dirname(uam.__file__), "uam.pyi")
    tree = ast.parse(open(stub_path).read())
    functions = {n.name for n in tree.body if isinstance(n, ast.FunctionDef)}
    classes = {n.name: n for n in tree.body if isinstance(n, ast.ClassDef)}
    module_functions = {n for n in dir(uam) if callable(getattr(uam, n)) and not n.startswith("_")
                        and not isinstance(getattr(uam, n), type)}
    assert functions == module_functions
    assert set(classes) == {n for n in dir(uam) if isinstance(getattr(uam, n), type)}
    motion_members = {n.name for n in classes["Motion"].body if isinstance(n, ast.FunctionDef)}
    assert motion_members == {n for n in dir(uam.Motion) if not n.startswith("_")}


def test_solve_all_of_the_order_n_motions_lists_what_uam_eval_lists():
    """order-3 (Newton's list) and order-n-rest (every real root) through uam.solve_all are the
    "branches": "all" lines of `uam eval`, bit for bit, with exactly one default each."""
    rng = np.random.default_rng(12)
    cases = [
        ({"method": "order-3"}, random_poses(rng, 2, 4)),
        ({"method": "order-n-rest", "order": 3}, np.array([[[0, 0], [1, 0], [0, 1]],
                                                           [[0, 0], [-6, 0], [0, -9]]], float)),
        ({"method": "jerk-rest"}, random_poses(rng, 3, 2)),
    ]
    for fields, poses in cases:
        line = {**fields, "poses": poses.tolist(), "times": TIMES, "branches": "all"}
        (answer,) = run_eval([line])
        if not answer["exists"]:
            continue
        ours = uam.solve_all(fields["method"], poses, order=fields.get("order", 0))
        assert ours["complete"] == answer["complete"]
        assert ours["searched"] == answer["searched"]
        assert len(ours["motions"]) == len(answer["motions"]) >= 1
        assert sum(m["default"] for m in ours["motions"]) == 1
        for mine, theirs in zip(ours["motions"], answer["motions"]):
            assert np.array_equal(mine["motion"].vertices(np.array(TIMES)), np.array(theirs["frames"]))
            assert mine["default"] == theirs["default"]
    # G1 = diag(-6, -9): both eigenvalues past lambda_c = -4.79, each with several real roots.
    listed = uam.solve_all("order-n-rest", cases[1][1], order=3)
    assert listed["complete"] and len(listed["motions"]) > 1
    with pytest.raises(uam.InvalidInput):
        uam.solve_all("order-n-rest", cases[1][1], order=2)
