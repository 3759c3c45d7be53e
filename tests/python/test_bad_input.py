"""Bad input from Python: one ValueError naming the field, with the command line's message."""

import math
import os
import re
import subprocess
import sys

import numpy as np
import pytest

import omnicaster as oc
import omnicaster.study as study
from conftest import DATA, python_env

SHORT = os.path.join(DATA, "short.toml")
PLAN_HEAD = f'robot = "paper-4"\nscripts = ["{SHORT}"]\n'  # a plan's first two lines


def study_cli(*args):
    """`python3 -m omnicaster.study ARGS`, ended (its stderr as text)."""
    return subprocess.run([sys.executable, "-m", "omnicaster.study", *map(str, args)],
                          env=python_env(), capture_output=True, text=True, timeout=120)


def test_an_unknown_override_names_the_key_and_the_nearest_one(cli):
    with pytest.raises(ValueError) as e:
        oc.Robot.load("paper-4", {"geometry.castor_offset": 0.03})
    message = str(e.value)
    assert "castor_offset" in message and "caster_offset" in message
    # the command line's message, word for word
    p = cli("analyze", "--set", "geometry.castor_offset=0.03", check=False)
    assert p.returncode == 2 and p.stderr.strip() == f"omnicaster: {message}"
    with pytest.raises(ValueError, match="castor"):
        oc.Simulation(SHORT, overrides={"geometry.castor_offset": 0.03})


def test_a_wrong_shaped_array_names_the_argument():
    r = oc.Robot.load("paper-4")
    with pytest.raises(ValueError, match=r"^steer: expected 4 angles \(one per module\), got shape \(3,\)"):
        oc.analyze(r, steer=[0.0, 0.1, 0.2])
    with pytest.raises(ValueError, match=r"^twist: .*got shape \(2, 2\)"):
        oc.analyze(r, twist=np.zeros((2, 2)))
    with pytest.raises(ValueError, match=r"^rates: expected 8 joint rates"):
        oc.forward_kinematics(r, np.zeros(4), np.zeros(7))
    with pytest.raises(ValueError, match=r"^size:"):
        oc.Simulation(SHORT).render_frame(size=(321, 240))


def test_a_non_finite_value_is_refused():
    r = oc.Robot.load("paper-4")
    with pytest.raises(ValueError, match=r"^wrench: element 0 is not a finite number"):
        oc.analyze(r, wrench=[math.inf, 0.0, 0.0])
    with pytest.raises(ValueError, match=r"^twist: .*within ±100"):
        oc.analyze(r, twist=[1e308, 0.0, 0.0])
    with pytest.raises(ValueError, match="geometry.caster_offset"):
        oc.Robot.load("paper-4", {"geometry.caster_offset": math.nan})
    with pytest.raises(ValueError, match=r"^faults\[steer\]"):
        oc.Simulation(SHORT, faults={"steer": (0, 1e308)})
    with pytest.raises(ValueError, match="overrides"):
        oc.Robot.load("paper-4", {"geometry.caster_offset": object()})


def test_a_plan_with_an_unknown_key_names_file_line_and_key(tmp_path):
    plan = tmp_path / "plan.toml"
    plan.write_text('robot = "paper-4"\nscripts = ["x.toml"]\n\n[grd]\n"geometry.count" = [3, 4]\n')
    with pytest.raises(study.PlanError, match=rf"^{plan}:4: unknown key 'grd' \(known: .*grid"):
        study.load_plan(str(plan))
    plan.write_text(f'robot = "paper-4"\nscripts = ["{SHORT}"]\n[grid]\n'
                    '"geometry.wheel_radios" = [0.04]\n')
    with pytest.raises(study.PlanError, match=r":4: key 'geometry.wheel_radios': .*wheel_radius"):
        study.run(str(plan), str(tmp_path / "out"), workers=1, progress=False)
    assert not (tmp_path / "out" / "results.csv").exists()
    # the command line: one line, exit 2
    p = study_cli(plan, "--out", tmp_path / "out")
    assert p.returncode == 2
    assert p.stderr.count("\n") == 1 and "geometry.wheel_radios" in p.stderr


@pytest.mark.parametrize("body, line, message", [
    ('plot = ["geometry.wheel_radius", "twist_rms"]\n[grid]\n"geometry.wheel_radius" = [0.04]\n',
     3, r"plot: 'twist_rms' is not a column of results\.csv"),
    ('[grid]\n"geometry.caster_offset" = [0.02, 0.03]\n"geometry.wheel_radius" = [0.04, nan]\n',
     5, r"key 'geometry.wheel_radius': .*must be a finite number, got nan"),
    ('[grid]\n"geometry.caster_offset" = [0.02, -0.01]\n',
     4, r"key 'geometry.caster_offset': .*must be within .*\(a physical range\), got -0.01"),
    ('[grid.geometry]\nwheel_radius = [0.04, inf]\n',
     4, r"key 'geometry.wheel_radius': .*must be a finite number, got inf"),
    ('[random]\nsamples = 4\n"geometry.count" = [2, 9]\n',
     5, r"key 'geometry.count': .*between 2 and 8 modules, got 9"),
    ('[random]\nsamples = 4\nseed = -1\n"geometry.caster_offset" = [0.01, 0.03]\n',
     5, r"\[random\] `seed` is a whole number from 0"),
    ('faults = [{}, {steer = [4, 2.0]}]\n', 3, r"faults: .*module 4 does not exist"),
    ('faults = [{steer = [1, 400.0]}]\n', 3, r"faults: faults\[steer\]: the offset must be within"),
    ('faults = [{drive = [0, inf]}]\n', 3, r"fault drive is \[MODULE, AMOUNT\] .*a finite amount"),
], ids=["plot column", "nan", "negative", "inf", "range end", "seed", "fault module",
        "fault amount", "fault inf"])
def test_a_plan_is_checked_whole_before_anything_is_written(tmp_path, body, line, message):
    plan = tmp_path / "plan.toml"
    plan.write_text(PLAN_HEAD + body)
    with pytest.raises(study.PlanError, match=rf"^{re.escape(str(plan))}:{line}: {message}"):
        study.run(str(plan), str(tmp_path / "out"), workers=1, progress=False)
    assert not (tmp_path / "out").exists()


@pytest.mark.parametrize("body, line, message", [
    ('[grid]\n"geometry.wheel_radius" = [0.04,\n  0.05, 0.04]\n', 4,
     r"grid key 'geometry.wheel_radius' gives 0.04 twice"),
    ('[grid.geometry]\ncaster_offset = [0.02, 0.03]\nwheel_radius = [0.04, 0.04]\n', 5,
     r"grid key 'geometry.wheel_radius' gives 0.04 twice"),
    ('[grid]\n"geometry.count" = [4, 4.0]\n', 4, r"grid key 'geometry.count' gives 4.0 twice"),
    ('worlds = ["flat", "wet-floor", "flat"]\n', 3, r"`worlds` names 'flat' twice"),
    ('faults = [{steer = [1, 2.0]}, {}, {steer = [1, 2.0]}]\n', 3, r"`faults` gives .* twice"),
], ids=["grid", "nested grid", "int and float", "worlds", "faults"])
def test_a_value_given_twice_is_refused(tmp_path, body, line, message):
    plan = tmp_path / "plan.toml"
    plan.write_text(PLAN_HEAD + body)
    with pytest.raises(study.PlanError, match=rf"^{re.escape(str(plan))}:{line}: {message}"):
        study.load_plan(str(plan))


def test_a_plan_of_more_runs_than_a_study_runs_is_refused_before_it_is_expanded(tmp_path):
    # ten keys of ten values: 10^10 combinations, refused at once without building a list of them
    keys = ["geometry.caster_offset", "geometry.wheel_radius", "mass.platform", "mass.module",
            "limits.steer_rate", "limits.drive_rate", "limits.linear_speed", "limits.angular_speed",
            "limits.linear_acceleration", "controller.pose_gain"]
    body = "[grid]\n" + "".join(f'"{k}" = [{", ".join(str(1 + j) for j in range(10))}]\n'
                                for k in keys)
    plan = tmp_path / "plan.toml"
    plan.write_text(PLAN_HEAD + body)
    with pytest.raises(study.PlanError, match=rf"^{re.escape(str(plan))}:3: the plan makes "
                       r"10000000000 runs \(1 scripts x 1 worlds x 1 faults x 10000000000 "
                       r"combinations\), more than a study runs \(1000000\)"):
        study.load_plan(str(plan))
    plan.write_text(PLAN_HEAD + '[random]\nsamples = 1000001\n"geometry.caster_offset" = [0.01, 0.03]\n')
    with pytest.raises(study.PlanError, match=r":4: \[random\] needs `samples`, a whole number "
                       r"from 1 to 1000000"):
        study.load_plan(str(plan))


def test_a_toml_syntax_error_names_its_line(tmp_path):
    plan = tmp_path / "plan.toml"
    for body, line in [('[grid]\n"geometry.wheel_radius" = [0.04 0.05]\n', 4),
                       ('robot = "paper-5"\n', 3),  # a key given twice
                       ('[grid]\n"geometry.wheel_radius" = [0.04,\n', 4)]:  # open at the end
        plan.write_text(PLAN_HEAD + body)
        with pytest.raises(study.PlanError) as e:
            study.load_plan(str(plan))
        assert re.fullmatch(rf"{re.escape(str(plan))}:{line}: TOML syntax error: [^()]+ \(.*\)",
                            str(e.value)), str(e.value)


def test_a_refused_command_line_leaves_results_csv_as_it_was(tmp_path):
    """Exit 2 and one line on stderr, and nothing in --out touched, for each refusal."""
    plan = tmp_path / "plan.toml"
    plan.write_text(PLAN_HEAD)
    out = tmp_path / "out"
    study.run(str(plan), str(out), workers=1, progress=False)
    before = (out / "results.csv").read_bytes()
    other = tmp_path / "other.toml"  # other columns
    other.write_text(PLAN_HEAD + '[grid]\n"geometry.wheel_radius" = [0.04]\n')
    broken = tmp_path / "broken.toml"
    broken.write_text(PLAN_HEAD + "[grid\n")
    file = tmp_path / "file"
    file.write_text("not a folder\n")
    for args, says in [
        ([plan, "--out", out, "--workers", "0"], "workers: a whole number from 1, got 0"),
        ([plan, "--out", out, "--workers", "two"], "--workers: invalid int value"),
        ([plan, "--out", out, "--workers", "1", "--scheduler", "tcp://127.0.0.1:1"], "not allowed"),
        ([other, "--out", out, "--resume"], "its columns are not this plan's"),
        ([broken, "--out", out], "TOML syntax error"),
        ([plan, "--out", out, "--scheduler", "no-port"], "scheduler: missing port"),
        ([plan, "--out", file], f"out: {file} is a file, not a folder"),
        ([plan, "--out", file / "sub"], f"out: {file} is a file, not a folder"),
    ]:
        p = study_cli(*args)
        assert (p.returncode, p.stderr.count("\n")) == (2, 1), p.stderr
        assert p.stderr.startswith("omnicaster.study: ") and says in p.stderr, p.stderr
        assert (out / "results.csv").read_bytes() == before
        assert sorted(os.listdir(out)) == ["plot.png", "results.csv"]
    assert file.read_text() == "not a folder\n"
