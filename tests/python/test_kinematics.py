"""The maneuver algorithms, saturation and the forward problem from Python: equal to the C++
library (through `fourws maneuver`), vectorised calls equal to scalar ones, bad input raising
ValueError with the field named."""

import math

import numpy as np
import pytest

import fourws
from conftest import cli_maneuver

PI = math.pi


def random_icrs(n, seed):
    """Seeded ICRs: R log-uniform over 1e-2 p .. 1e3 p, plus translations (inf) and point
    turns (0, given by omega in the separate point-turn cases)."""
    rng = np.random.default_rng(seed)
    p = fourws.RobotGeometry.paper().p
    R = p * np.exp(rng.uniform(np.log(1e-2), np.log(1e3), n))
    R[::7] = np.inf
    beta = rng.uniform(-PI, PI, n)
    d = rng.integers(0, 2, n)
    V = rng.uniform(0.0, 3.0, n)
    return R, beta, d, V


def json_number(x):
    return "inf" if math.isinf(x) else float(x)


def from_json(x):
    return math.inf if x == "inf" else x


@pytest.mark.parametrize("algorithm", ["constrained", "generic"])
def test_equals_the_cli_on_random_icrs(geom, algorithm):
    R, beta, d, V = random_icrs(60, seed=algorithm == "generic")
    reqs = [{"id": i, "icr": {"R": json_number(R[i]), "beta": float(beta[i]), "d": int(d[i])},
             "V": float(V[i]), "algorithm": algorithm} for i in range(len(R))]
    # Point turns (R = 0, omega) and a pivot about wheel 4 (a singular wheel).
    reqs.append({"id": "turn", "icr": {"R": 0, "beta": 0.3, "d": 1}, "omega": -0.7,
                 "algorithm": algorithm})
    reqs.append({"id": "pivot", "icr": {"R": geom.p, "beta": -PI + geom.gamma0, "d": 0},
                 "V": 0.0, "algorithm": algorithm})
    resp = cli_maneuver(reqs)
    assert all("error" not in r for r in resp), resp
    wc = fourws.maneuver(geom, R, beta, d, V, algorithm=algorithm)
    for i in range(len(R)):
        np.testing.assert_array_equal(wc.delta[i], resp[i]["delta"])
        np.testing.assert_array_equal(wc.V[i], resp[i]["V"])
        np.testing.assert_array_equal(wc.r[i], [from_json(x) for x in resp[i]["r"]])
        np.testing.assert_array_equal(wc.singular[i], resp[i]["singular"])
        assert wc.omega[i] == resp[i]["omega"]
    turn = fourws.maneuver(geom, 0.0, 0.3, 1, omega=-0.7, algorithm=algorithm)
    np.testing.assert_array_equal(turn.delta, resp[-2]["delta"])
    np.testing.assert_array_equal(turn.V, resp[-2]["V"])
    pivot = fourws.maneuver(geom, geom.p, -PI + geom.gamma0, 0, 0.0, algorithm=algorithm)
    np.testing.assert_array_equal(pivot.singular, resp[-1]["singular"])
    np.testing.assert_array_equal(pivot.delta, resp[-1]["delta"])


def test_vectorised_equals_scalar_calls(geom):
    R, beta, d, V = random_icrs(500, seed=7)
    for fn in (fourws.constrained_maneuver, fourws.generic_maneuver):
        delta, speed = fn(geom, R, beta, d, V)
        assert delta.shape == (500, 4) and speed.shape == (500, 4)
        for i in range(0, 500, 11):
            d1, v1 = fn(geom, float(R[i]), float(beta[i]), int(d[i]), float(V[i]))
            assert d1.shape == (4,) and v1.shape == (4,)
            np.testing.assert_array_equal(d1, delta[i])
            np.testing.assert_array_equal(v1, speed[i])


def test_scalars_broadcast_against_arrays(geom):
    R = np.array([0.5, 1.0, np.inf])
    delta, V = fourws.constrained_maneuver(geom, R, -1.2, 1, 0.4)
    for i, r in enumerate(R):
        d1, v1 = fourws.constrained_maneuver(geom, r, -1.2, 1, 0.4)
        np.testing.assert_array_equal(delta[i], d1)
        np.testing.assert_array_equal(V[i], v1)
    # d as floats 0.0 / 1.0 and as a list, beta as a list: the same results.
    d2, v2 = fourws.constrained_maneuver(geom, list(R), [-1.2] * 3, [1.0, 1.0, 1.0], 0.4)
    np.testing.assert_array_equal(delta, d2)
    np.testing.assert_array_equal(V, v2)


def test_ranges_and_speeds(geom):
    R, beta, d, V = random_icrs(2000, seed=3)
    c = fourws.maneuver(geom, R, beta, d, V)
    g = fourws.maneuver(geom, R, beta, d, V, algorithm="generic")
    assert np.all(np.abs(c.delta) <= PI / 2)
    assert np.all((g.delta > -PI) & (g.delta <= PI))
    assert np.all(g.V >= 0)
    # The constrained wheel is the generic one, or turned by pi with the speed reversed.
    same = np.isclose(c.delta, g.delta, atol=1e-12) & (c.V == g.V)
    turned = np.isclose(np.cos(c.delta - g.delta), -1.0) & (c.V == -g.V)
    assert np.all(same | turned)


def test_translation_and_point_turn(geom):
    delta, V = fourws.constrained_maneuver(geom, fourws.inf, PI / 2, 0, 0.8)
    np.testing.assert_array_equal(delta, [0.0] * 4)  # beta = pi/2, d = 0: straight ahead
    np.testing.assert_array_equal(V, [0.8] * 4)
    turn = fourws.maneuver(geom, 0.0, 0.0, 0, omega=2.0)
    np.testing.assert_allclose(np.abs(turn.V), 2.0 * geom.p, rtol=1e-15)
    np.testing.assert_allclose(turn.r, geom.p, rtol=1e-15)
    assert turn.omega == 2.0


def test_bad_input_names_the_field(geom):
    with pytest.raises(ValueError, match=r"element 1: R = nan"):
        fourws.constrained_maneuver(geom, [0.5, np.nan], 0.0, 0, 0.3)
    with pytest.raises(ValueError, match=r"^R = -1: must be >= 0"):
        fourws.constrained_maneuver(geom, -1.0, 0.0, 0, 0.3)
    with pytest.raises(ValueError, match=r"beta = inf"):
        fourws.constrained_maneuver(geom, 1.0, np.inf, 0, 0.3)
    with pytest.raises(ValueError, match=r"R: expected a scalar or an array of shape \(N,\), got shape \(2, 2\)"):
        fourws.constrained_maneuver(geom, np.ones((2, 2)), 0.0, 0, 0.3)
    with pytest.raises(ValueError, match=r"beta: length 3 does not match R's length 2"):
        fourws.constrained_maneuver(geom, [1.0, 2.0], [0.0, 0.1, 0.2], 0, 0.3)
    with pytest.raises(ValueError, match=r"element 2: d = 2"):
        fourws.constrained_maneuver(geom, 1.0, 0.0, [0, 1, 2], 0.3)
    with pytest.raises(ValueError, match=r"d = 0.5"):
        fourws.constrained_maneuver(geom, 1.0, 0.0, 0.5, 0.3)
    with pytest.raises(ValueError, match=r"^V: a point turn \(R = 0\) is given by omega"):
        fourws.constrained_maneuver(geom, 0.0, 0.0, 0, 0.3)
    with pytest.raises(ValueError, match=r"^V = -0.3"):
        fourws.constrained_maneuver(geom, 1.0, 0.0, 0, -0.3)
    with pytest.raises(ValueError, match=r"^omega = 1: must be of the sign of d"):
        fourws.constrained_maneuver(geom, 1.0, 0.0, 1, omega=1.0)
    with pytest.raises(ValueError, match=r"V, omega: give exactly one"):
        fourws.constrained_maneuver(geom, 1.0, 0.0, 0, 0.3, omega=0.1)
    with pytest.raises(ValueError, match=r"V, omega: give exactly one"):
        fourws.constrained_maneuver(geom, 1.0, 0.0, 0)
    with pytest.raises(ValueError, match=r"algorithm = 'fast'"):
        fourws.maneuver(geom, 1.0, 0.0, 0, 0.3, algorithm="fast")


def test_geometry_and_limits_validate():
    with pytest.raises(ValueError, match=r"^L = -1: must be finite and > 0"):
        fourws.RobotGeometry(L=-1.0, W=0.5)
    with pytest.raises(ValueError, match=r"^W = nan"):
        fourws.RobotGeometry(L=0.5, W=float("nan"))
    g = fourws.RobotGeometry(L=0.522, W=0.593)
    assert g.p == pytest.approx(0.5 * math.hypot(0.522, 0.593), rel=1e-15)
    np.testing.assert_array_equal(g.wheels[3], [-0.261, -0.2965])
    with pytest.raises(ValueError, match=r"v_max = -1"):
        fourws.RobotLimits(v_max=-1.0)
    assert fourws.RobotLimits(mu=fourws.inf).mu == fourws.inf


def test_saturate_equals_the_cli(geom):
    R, beta, d, V = random_icrs(40, seed=11)
    V = V * 3  # many bind
    reqs = [{"icr": {"R": json_number(R[i]), "beta": float(beta[i]), "d": int(d[i])},
             "V": float(V[i]), "limits": {"v_max": 1.0, "mu": 0.6}} for i in range(len(R))]
    resp = cli_maneuver(reqs)
    scaled, sat = fourws.saturate(fourws.maneuver(geom, R, beta, d, V),
                                  fourws.RobotLimits.wheel_only(1.0, 0.6))
    for i in range(len(R)):
        np.testing.assert_array_equal(scaled.V[i], resp[i]["V"])
        assert sat.scale[i] == resp[i]["scale"]
        assert sat.limit[i] == resp[i].get("binding", {}).get("limit", "none")
    assert np.all(np.abs(scaled.V) <= 1.0)
    one, one_sat = fourws.saturate(fourws.maneuver(geom, float(R[1]), float(beta[1]), int(d[1]),
                                                   float(V[1])),
                                   fourws.RobotLimits.wheel_only(1.0, 0.6))
    np.testing.assert_array_equal(one.V, scaled.V[1])
    assert one_sat.scale == sat.scale[1]


def test_forward_problem_inverts_the_maneuver(geom):
    rng = np.random.default_rng(5)
    n = 300
    R = geom.p * np.exp(rng.uniform(np.log(0.5), np.log(50.0), n))
    beta = rng.uniform(-PI, PI, n)
    d = rng.integers(0, 2, n)
    wc = fourws.maneuver(geom, R, beta, d, 0.5)
    keep = ~wc.singular.any(axis=1)
    est = fourws.icr_from_steering(geom, wc.delta[keep])
    assert np.all(est.kind == "finite")
    np.testing.assert_allclose(est.R, R[keep], rtol=1e-7)
    np.testing.assert_allclose(np.cos(est.beta - beta[keep]), 1.0, atol=1e-12)
    twist, residual = fourws.twist_from_wheels(geom, wc.delta, wc.V)
    assert twist.shape == (n, 3)
    np.testing.assert_allclose(twist[:, 2], wc.omega, atol=1e-12)
    assert np.all(residual < 1e-12)
    motion = fourws.icr_from_twist(twist[:, 0], twist[:, 1], twist[:, 2])
    np.testing.assert_allclose(motion.R, R, rtol=1e-9)
    np.testing.assert_array_equal(motion.d, d)
    parallel = fourws.icr_from_steering(geom, [0.3, 0.3, 0.3, 0.3])
    assert parallel.kind == "infinite" and parallel.R == fourws.inf


def test_forward_problem_equals_the_cli(geom):
    deltas = [[0.1, -0.2, 0.3, 0.05], [0.3, 0.3, 0.3, 0.3], [0.5, 0.2, -0.1, -0.3]]
    resp = cli_maneuver([{"op": "icr", "delta": dl} for dl in deltas])
    est = fourws.icr_from_steering(geom, deltas)
    for i in range(len(deltas)):
        assert est.kind[i] == resp[i]["kind"]
        assert est.R[i] == from_json(resp[i]["R"])
        assert est.beta[i] == resp[i]["beta"]
        assert est.residual[i] == resp[i]["residual"]


def test_forward_problem_bad_input(geom):
    with pytest.raises(ValueError, match=r"delta: expected an array of shape \(4,\) or \(N, 4\), got shape \(3,\)"):
        fourws.icr_from_steering(geom, [0.1, 0.2, 0.3])
    with pytest.raises(ValueError, match=r"element 1: delta"):
        fourws.icr_from_steering(geom, [[0.0] * 4, [0.0, np.nan, 0.0, 0.0]])
    with pytest.raises(ValueError, match=r"V: shape does not match delta's"):
        fourws.twist_from_wheels(geom, np.zeros((3, 4)), np.zeros((2, 4)))
    with pytest.raises(ValueError, match=r"ignore: at least two wheels"):
        fourws.icr_from_steering(geom, [0.0] * 4, ignore=[True, True, True, False])


def test_stub_declares_every_public_name():
    import ast
    import pathlib
    stub = pathlib.Path(fourws.__file__).with_suffix(".pyi")
    tree = ast.parse(stub.read_text())
    declared = set()
    for node in tree.body:
        if isinstance(node, (ast.ClassDef, ast.FunctionDef)):
            declared.add(node.name)
        elif isinstance(node, ast.AnnAssign):
            declared.add(node.target.id)
    assert set(fourws.__all__) <= declared, set(fourws.__all__) - declared
    for name in fourws.__all__:
        assert getattr(fourws, name).__doc__ or not callable(getattr(fourws, name)), name


def test_saturate_bad_input(geom):
    wc = fourws.maneuver(geom, [1.0, 2.0], 0.0, 0, 0.5)
    bad = wc._replace(r=np.array([[1.0] * 4, [1.0, -1.0, 1.0, 1.0]]))
    with pytest.raises(ValueError, match=r"element 1: r2 = -1"):
        fourws.saturate(bad, fourws.RobotLimits.paper())
    with pytest.raises(ValueError, match=r"r: shape does not match V's"):
        fourws.saturate(wc._replace(r=wc.r[:1]), fourws.RobotLimits.paper())
