"""analyze from Python against `analyze --json`, and the kinematics against identities."""

import glob
import math
import os

import numpy as np
import pytest

import omnicaster as oc
from conftest import ASSETS

ROBOTS = sorted(os.path.splitext(os.path.basename(p))[0]
                for p in glob.glob(os.path.join(ASSETS, "robots", "*.toml")))


def assert_same(py, js, path="", rtol=1e-12):
    """The Python value equals the JSON one: dicts key for key, arrays element for element
    (null as NaN), numbers within rtol."""
    if isinstance(js, dict):
        assert isinstance(py, dict), path
        assert sorted(py) == sorted(js), path
        for k in js:
            assert_same(py[k], js[k], f"{path}.{k}", rtol)
    elif isinstance(py, np.ndarray):
        expected = np.array([[np.nan if x is None else x for x in row] if isinstance(row, list)
                             else (np.nan if row is None else row) for row in js], dtype=float)
        assert py.shape == expected.shape, path
        np.testing.assert_allclose(py.astype(float), expected, rtol=rtol, atol=rtol,
                                   equal_nan=True, err_msg=path)
    elif isinstance(js, list):
        assert isinstance(py, list) and len(py) == len(js), path
        for i, (a, b) in enumerate(zip(py, js)):
            assert_same(a, b, f"{path}[{i}]", rtol)
    elif isinstance(js, float) or isinstance(py, float):
        assert py is not None and js is not None, path
        assert math.isclose(py, js, rel_tol=rtol, abs_tol=rtol), (path, py, js)
    else:
        assert py == js, path


def configurations(robot, count, seed):
    """Random steer angles, twists and wrenches (the first: all wheels along x, at rest)."""
    rng = np.random.default_rng(seed)
    n = oc.Robot.load(robot).count
    yield [0.0] * n, [0.3, 0.0, 0.0], [20.0, 0.0, 0.0]
    for _ in range(count - 1):
        steer = [round(float(x), 6) for x in rng.uniform(-180, 180, n)]
        twist = [round(float(x), 6) for x in rng.uniform(-0.8, 0.8, 3)]
        wrench = [round(float(x), 6) for x in rng.uniform(-80, 80, 3)]
        yield steer, twist, wrench


def text(values):
    return ",".join(repr(v) for v in values)


@pytest.mark.parametrize("robot", ROBOTS)
def test_analyze_equals_the_command_line(robot, cli_json):
    r = oc.Robot.load(robot)
    for k, (steer, twist, wrench) in enumerate(configurations(robot, 20, seed=len(robot))):
        capacity = k % 4 == 0  # the capacity sets on every fourth (they take a millisecond or so)
        args = ["analyze", "--json", "--robot", robot, "--steer-deg", text(steer),
                "--twist", text(twist), "--wrench", text(wrench)]
        expected = cli_json(*args, *(["--capacity"] if capacity else []))
        got = oc.analyze(r, steer_deg=steer, twist=twist, wrench=wrench, capacity=capacity)
        assert_same(got, expected, f"{robot} #{k}")


def test_overrides_reach_the_analysis(cli_json):
    r = oc.Robot.load("xr4000", {"geometry.caster_offset": 0.031, "mass.chassis": 12.5})
    expected = cli_json("analyze", "--json", "--robot", "xr4000", "--set",
                        "geometry.caster_offset=0.031", "--set", "mass.chassis=12.5",
                        "--heading-deg", "30")
    assert_same(oc.analyze(r, heading_deg=30.0), expected)
    assert r.geometry["caster_offset"] == 0.031


def test_forward_kinematics_inverts_the_inverse_jacobian():
    r = oc.Robot.load("paper-4")
    rng = np.random.default_rng(7)
    for _ in range(20):
        steer = rng.uniform(-np.pi, np.pi, r.count)
        inverse = oc.inverse_jacobian(r, steer)
        forward = oc.forward_jacobian(r, steer)
        np.testing.assert_allclose(forward @ inverse, np.eye(3), atol=1e-12)
        twist = rng.uniform(-1, 1, 3)
        rates = oc.inverse_kinematics(r, steer, twist)
        np.testing.assert_allclose(rates, inverse @ twist, atol=1e-12)
        fk = oc.forward_kinematics(r, steer, rates)
        np.testing.assert_allclose(fk["twist"], twist, atol=1e-12)
        assert fk["residual_norm"] < 1e-12


def test_inertias_ellipses_and_studies_agree_with_analyze():
    r = oc.Robot.load("paper-3")
    steer = np.radians([10.0, -20.0, 30.0])
    a = oc.analyze(r, steer=steer)
    np.testing.assert_array_equal(oc.inertias(r, steer)["task_space"], a["task_space_inertia"])
    e = oc.ellipses(r, steer)
    assert e["maneuverability"]["condition"] == a["condition_number"]["maneuverability"]
    assert e["inertia_paper"]["condition"] == a["condition_number"]["inertia_paper"]
    # the ellipsoid's quadric reaches 1 along each drawn axis at its semi-axis length
    q = oc.ellipsoids(r, steer)["inertia"]
    for k in range(3):
        x = q["directions"][:, k] * q["semi_axes"][k]
        assert x @ q["shape"] @ x == pytest.approx(1.0, rel=1e-12)
    polar = oc.polar_sweep(r, counts=[3], step_deg=30.0)
    np.testing.assert_allclose(polar["heading_deg"], [30.0 * k for k in range(12)], atol=1e-12)
    assert np.all(polar["cond_paper"] >= 1.0)
    forces = oc.internal_forces(r, [30.0, 0.0, 2.0], steer=steer)
    assert set(forces) == {"min_torque", "zero_internal", "grip_balanced"}
    assert forces["zero_internal"]["internal_force"] < 1e-9


def test_design_search_equals_the_command_line(cli_json):
    r = oc.Robot.load("paper-4")
    got = oc.design_search(r, (0.005, 0.05), objective="acceleration")
    expected = cli_json("design", "--json", "--robot", "paper-4", "--offset-range", "0.005:0.05",
                        "--objective", "acceleration")
    assert_same(got, expected)
