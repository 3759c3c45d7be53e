"""plan() from Python against `plan --json`: a route file's plan the same to 1e-12, waypoints and
obstacles given in Python the same as the same route written as a file, and bad waypoints refused
with ValueError naming them."""

import json
import os

import numpy as np
import pytest

import omnicaster as oc
from conftest import ASSETS

CORRIDOR = os.path.join(ASSETS, "routes", "corridor.toml")


def test_a_route_files_plan_is_plan_json(cli):
    expected = json.loads(cli("plan", "--route", CORRIDOR, "--json").stdout)
    got = oc.plan(CORRIDOR)
    assert got["time"] == pytest.approx(expected["time"], rel=1e-12)
    assert got["min_clearance"] == pytest.approx(expected["min_clearance"], rel=1e-12)
    samples = got["samples"]
    assert samples["pose"].shape == (len(expected["samples"]), 3)
    assert samples["steer"].shape == (len(expected["samples"]), 4)
    np.testing.assert_allclose(samples["joint_torques"],
                               [s["joint_torques"] for s in expected["samples"]], rtol=1e-12,
                               atol=1e-12)
    assert samples["binding"] == [s["binding"] for s in expected["samples"]]


def test_waypoints_in_python_are_the_same_route_as_a_file(cli, tmp_path):
    route = tmp_path / "route.toml"
    route.write_text('robot = "paper-4-motors"\n[[waypoint]]\npose = [0.0, 0.0, 0.0]\n'
                     '[[waypoint]]\npose = [2.0, 1.0, 45.0]\nmax_speed = 0.6\n'
                     '[[waypoint]]\npose = [3.0, 0.0, 90.0]\n'
                     '[[obstacle]]\ncircle = [1.5, -0.2, 0.2]\n')
    expected = json.loads(cli("plan", "--route", str(route), "--json").stdout)
    got = oc.plan([(0, 0, 0), {"pose": [2.0, 1.0, 45.0], "max_speed": 0.6}, (3, 0, 90)],
                  robot="paper-4-motors", obstacles=[(1.5, -0.2, 0.2)])
    assert got["time"] == pytest.approx(expected["time"], rel=1e-12)
    np.testing.assert_allclose(got["samples"]["t"], [s["t"] for s in expected["samples"]],
                               rtol=1e-12, atol=1e-12)


def test_bad_waypoints_are_named():
    with pytest.raises(ValueError, match=r"route\[1\]: expected x, y, theta_deg, got shape \(2,\)"):
        oc.plan([(0, 0, 0), (1, 2)], robot="paper-4")
    with pytest.raises(ValueError, match=r"waypoint\[1\].pose\[0\]: must be a finite number"):
        oc.plan([(0, 0, 0), {"pose": [float("nan"), 0, 0]}], robot="paper-4")
    with pytest.raises(ValueError, match=r"waypoints need a robot"):
        oc.plan([(0, 0, 0), (1, 0, 0)])
    with pytest.raises(ValueError, match=r"waypoint\[1\]: the footprint there overlaps obstacle 0"):
        oc.plan([(0, 0, 0), (2, 0, 0)], robot="paper-4", obstacles=[(2.0, 0.0, 0.3)])
