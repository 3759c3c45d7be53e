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


def test_the_energy_objective_is_plan_json_and_trades_time_for_energy(cli):
    expected = json.loads(cli("plan", "--route", CORRIDOR, "--objective", "energy", "--weight",
                              "10", "--json").stdout)
    got = oc.plan(CORRIDOR, objective="energy", weight=10)
    fastest = oc.plan(CORRIDOR)
    assert got["objective"] == "energy" and got["weight"] == 10
    assert got["time"] == pytest.approx(expected["time"], rel=1e-12)
    assert got["energy"] == pytest.approx(expected["energy"], rel=1e-12)
    assert got["time"] > fastest["time"] and got["energy"] < fastest["energy"]
    assert got["energy"] + 10 * got["time"] < fastest["energy"] + 10 * fastest["time"]
    with pytest.raises(ValueError, match="weight"):
        oc.plan(CORRIDOR, weight=10)
    with pytest.raises(ValueError, match="objective"):
        oc.plan(CORRIDOR, objective="speed")


def test_bad_waypoints_are_named():
    with pytest.raises(ValueError, match=r"route\[1\]: expected x, y, theta_deg, got shape \(2,\)"):
        oc.plan([(0, 0, 0), (1, 2)], robot="paper-4")
    with pytest.raises(ValueError, match=r"waypoint\[1\].pose\[0\]: must be a finite number"):
        oc.plan([(0, 0, 0), {"pose": [float("nan"), 0, 0]}], robot="paper-4")
    with pytest.raises(ValueError, match=r"waypoints need a robot"):
        oc.plan([(0, 0, 0), (1, 0, 0)])
    with pytest.raises(ValueError, match=r"waypoint\[1\]: the footprint there overlaps obstacle 0"):
        oc.plan([(0, 0, 0), (2, 0, 0)], robot="paper-4", obstacles=[(2.0, 0.0, 0.3)])


def test_a_study_of_routes_reports_each_rows_plan_time(tmp_path):
    import omnicaster.study as study
    plan = tmp_path / "plan.toml"
    plan.write_text('robot = "paper-4-motors"\nroutes = ["swerve"]\n[grid]\n'
                    '"limits.linear_acceleration" = [5.0]\n'
                    '"geometry.caster_offset" = [0.01, 0.02, 0.04]\n')
    rows = study.run(str(plan), str(tmp_path / "out"), workers=1, progress=False)
    assert [r["error"] for r in rows] == ["", "", ""]
    for r in rows:
        robot = oc.Robot.load("paper-4-motors", {"limits.linear_acceleration": 5.0,
                                                 "geometry.caster_offset": float(r["geometry.caster_offset"])})
        expected = oc.plan(os.path.join(ASSETS, "routes", "swerve.toml"), robot=robot)["time"]
        assert float(r["plan_time"]) == pytest.approx(expected, rel=1e-12)
    times = [float(r["plan_time"]) for r in rows]
    assert times[1] < times[0] and times[1] < times[2]  # b = 20 mm is the fastest of the three
    assert (tmp_path / "out" / "plot.png").exists()
    with pytest.raises(study.PlanError, match=r"give `scripts` \(runs\) or `routes` \(plans\)"):
        bad = tmp_path / "bad.toml"
        bad.write_text('robot = "paper-4"\nscripts = ["spin"]\nroutes = ["swerve"]\n')
        study.load_plan(str(bad))
