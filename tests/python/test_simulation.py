"""Simulation from Python against `simulate` and `render`: the same states, telemetry, summary
and pixels."""

import csv
import os
import subprocess

import numpy as np
import pytest

import omnicaster as oc
from conftest import ASSETS, DATA

FIGURE8 = os.path.join(ASSETS, "demos", "figure8.toml")


@pytest.mark.parametrize("controller", ["kinematic", "operational_space"])
def test_figure8_gives_the_command_lines_state_hash(controller, cli_json):
    expected = cli_json("simulate", "--script", FIGURE8, "--controller", controller, "--json")
    got = oc.simulate(FIGURE8, controller=controller)
    assert got["state_hash"] == expected["state_hash"]
    for key in ("twist_rms_error", "odometry_error", "max_grip_use", "internal_force_max", "duty"):
        assert got[key] == expected[key], key
    assert got["steps"] == expected["steps"] == 20000


def test_stepping_in_chunks_changes_nothing():
    whole = oc.Simulation(os.path.join(DATA, "short.toml"), telemetry_every=0)
    whole.run()
    chunked = oc.Simulation(os.path.join(DATA, "short.toml"), telemetry_every=0)
    while chunked.step(137) == 137:
        pass
    assert chunked.done and chunked.steps == whole.steps == 3000
    assert chunked.state["state_hash"] == whole.state["state_hash"]


def test_telemetry_equals_the_csv(cli, tmp_path):
    path = tmp_path / "t.csv"
    cli("simulate", "--script", os.path.join(DATA, "short.toml"), "--telemetry", str(path),
        "--telemetry-every", "10")
    sim = oc.Simulation(os.path.join(DATA, "short.toml"), telemetry_every=10)
    sim.run()
    got = sim.telemetry()
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    assert list(got) == rows[0]
    for j, name in enumerate(rows[0]):
        np.testing.assert_array_equal(got[name], [float(r[j]) for r in rows[1:]], err_msg=name)


def test_faults_and_sets_from_python_equal_the_scripts_events(tmp_path, cli_json):
    # the same changes as script events at t = 1.2 s, and as calls at that time from Python
    text = open(os.path.join(DATA, "short.toml")).read().replace('robot = "paper-4"',
                                                                 f'robot = "{ASSETS}/robots/paper-4.toml"')
    scripted = text.replace("[[event]]\nt = 1.5", "[[event]]\nt = 1.2\nfault = { steer = [1, 2.0] }\n"
                            "set = { \"controller.pose_gain\" = 3.0, \"geometry.caster_offset\" = 0.025 }"
                            "\n\n[[event]]\nt = 1.5")
    assert scripted != text
    (tmp_path / "events.toml").write_text(scripted)
    expected = cli_json("simulate", "--script", str(tmp_path / "events.toml"), "--json")
    sim = oc.Simulation(oc.Script.parse(text, "<test>", str(tmp_path)), telemetry_every=0)
    sim.step(1200)
    sim.fault(steer=(1, 2.0))
    sim.set({"controller.pose_gain": 3.0, "geometry.caster_offset": 0.025})
    sim.run()
    assert sim.summary()["state_hash"] == expected["state_hash"]
    # a fault from t = 0 is the command line's --perturb-steer
    expected = cli_json("simulate", "--script", os.path.join(DATA, "short.toml"), "--json",
                        "--perturb-steer", "1,2")
    got = oc.simulate(os.path.join(DATA, "short.toml"), faults={"steer": (1, 2.0)})
    assert got["state_hash"] == expected["state_hash"]


def test_set_and_fault_before_the_first_step_are_the_scripts_events_at_t0(tmp_path, cli_json):
    # a design key (the offset: the vehicle is built from it) and a controller key, at t = 0
    text = open(os.path.join(DATA, "short.toml")).read()
    scripted = text.replace("[[event]]\nt = 0.0\n", "[[event]]\nt = 0.0\nfault = { drive = [2, 1.05] }\n"
                            "set = { \"controller.pose_gain\" = 3.0, \"geometry.caster_offset\" = 0.025 }\n", 1)
    assert scripted != text
    (tmp_path / "events.toml").write_text(scripted)
    expected = cli_json("simulate", "--script", str(tmp_path / "events.toml"), "--json")
    unchanged = cli_json("simulate", "--script", os.path.join(DATA, "short.toml"), "--json")
    assert expected["state_hash"] != unchanged["state_hash"]
    sim = oc.Simulation(os.path.join(DATA, "short.toml"), telemetry_every=0)
    sim.set({"controller.pose_gain": 3.0, "geometry.caster_offset": 0.025})
    sim.fault(drive=(2, 1.05))
    sim.run()
    assert sim.summary()["state_hash"] == expected["state_hash"]
    # a bad key or value raises at once, before and after the first step, and changes nothing
    for steps in (0, 10):
        sim = oc.Simulation(os.path.join(DATA, "short.toml"), telemetry_every=0)
        sim.step(steps)
        with pytest.raises(ValueError, match="unknown key 'caster_ofset'"):
            sim.set({"geometry.caster_ofset": 0.025})
        with pytest.raises(ValueError, match="geometry.caster_offset"):
            sim.set({"geometry.caster_offset": -1.0})
        with pytest.raises(ValueError, match="module 9 does not exist \\(the robot has 4"):
            sim.fault(drive=(9, 1.05))
        sim.run()
        assert sim.summary()["state_hash"] == unchanged["state_hash"]
    with pytest.raises(ValueError, match="module 9 does not exist \\(the robot has 4"):
        oc.Simulation(os.path.join(DATA, "short.toml"), faults={"steer": (9, 1.0)})


def test_a_script_built_in_python_runs_like_its_file(cli_json, tmp_path):
    spec = {"robot": "paper-4", "duration": 1.0, "controller": "operational_space",
            "events": [{"t": 0.0, "twist": [0.2, 0.1, 0.0]},
                       {"t": 0.5, "waypoint": [0.3, 0.2, 45.0]}]}
    script = oc.Script.from_dict(spec)
    (tmp_path / "s.toml").write_text(script.to_toml())
    expected = cli_json("simulate", "--script", str(tmp_path / "s.toml"), "--json")
    assert oc.simulate(script)["state_hash"] == expected["state_hash"]


def test_a_trajectory_from_arrays_runs_like_its_csv(cli_json, tmp_path):
    # a quarter of a lemniscate from rest to rest, poses every 0.25 s (theta in radians here)
    t = np.linspace(0.0, 5.0, 21)
    u = t / 5.0
    phase = 0.5 * np.pi * u ** 3 * (10 - 15 * u + 6 * u ** 2)
    pose = np.column_stack([np.sin(phase), 0.5 * np.sin(2 * phase), 0.2 * np.sin(phase)])
    script = oc.Script.from_trajectory("paper-4", t, pose, duration=6.0,
                                       controller="operational_space")
    with open(tmp_path / "t.csv", "w") as f:
        f.write("t,x,y,theta_deg\n")
        for ti, (x, y, th) in zip(t, pose):
            f.write(f"{ti!r},{x!r},{y!r},{np.degrees(th)!r}\n")
    (tmp_path / "s.toml").write_text('robot = "paper-4"\nduration = 6.0\n'
                                     'controller = "operational_space"\ntrajectory = "t.csv"\n')
    expected = cli_json("simulate", "--script", str(tmp_path / "s.toml"), "--json")
    got = oc.simulate(script)
    assert got["state_hash"] == expected["state_hash"]
    assert got["twist_rms_error"]["linear"] < 0.01
    # the arrays are checked as the file is: a pose table of the wrong shape, a start away from
    # the origin
    with pytest.raises(ValueError, match=r"pose: expected shape \(21, 3\)"):
        oc.Script.from_trajectory("paper-4", t, pose[:, :2])
    with pytest.raises(ValueError, match="the trajectory starts at"):
        oc.Script.from_trajectory("paper-4", t, pose + 0.5)


def decode_png(path, width, height):
    """The PNG's RGB pixels, decoded by ffmpeg (a decoder independent of the program's)."""
    raw = subprocess.run(["ffmpeg", "-v", "error", "-i", str(path), "-f", "rawvideo", "-pix_fmt",
                          "rgb24", "-"], capture_output=True, check=True, timeout=60).stdout
    return np.frombuffer(raw, dtype=np.uint8).reshape(height, width, 3)


def test_render_frame_equals_the_pngs(cli, tmp_path):
    script = os.path.join(DATA, "short.toml")
    cli("render", "--script", script, "--out", str(tmp_path), "--fps", "4", "--size", "320x240",
        "--panels", "wheels,ellipses")
    sim = oc.Simulation(script, telemetry_every=0)
    frames = 0
    for k in range(13):  # 3 s at 4 frames per second, frame 0 at t = 0
        t = k / 4
        while not sim.done and (sim.steps + 0.5) * sim.dt <= t:
            sim.step()
        got = sim.render_frame(panels=["wheels", "ellipses"], size=(320, 240), fps=4)
        assert got.shape == (240, 320, 3) and got.dtype == np.uint8
        expected = decode_png(tmp_path / f"frame_{k:05d}.png", 320, 240)
        np.testing.assert_array_equal(got, expected, err_msg=f"frame {k}")
        frames += 1
    assert frames == 13
    assert got.std() > 10  # a picture, not a blank


def test_a_plant_from_python_is_the_command_lines_plant(cli_json, tmp_path):
    text = open(os.path.join(ASSETS, "robots", "paper-4.toml")).read()
    plant = tmp_path / "as-built.toml"
    plant.write_text(text + "\n[[module]]\nwheel_radius = 0.049\n[[module]]\nsteer_offset_deg = 1.5\n")
    script = os.path.join(DATA, "short.toml")
    expected = cli_json("simulate", "--script", script, "--plant", str(plant), "--json")
    sim = oc.Simulation(script, plant=str(plant), telemetry_every=0)
    sim.run()
    assert sim.summary()["state_hash"] == expected["state_hash"]
    assert expected["state_hash"] != oc.simulate(script)["state_hash"]
