"""Bad input from Python: one ValueError naming the field, with the command line's message."""

import math
import os

import numpy as np
import pytest

import omnicaster as oc
import omnicaster.study as study
from conftest import DATA, python_env

SHORT = os.path.join(DATA, "short.toml")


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
    import subprocess
    import sys

    p = subprocess.run([sys.executable, "-m", "omnicaster.study", str(plan), "--out",
                        str(tmp_path / "out")], env=python_env(), capture_output=True, text=True,
                       timeout=60)
    assert p.returncode == 2
    assert p.stderr.count("\n") == 1 and "geometry.wheel_radios" in p.stderr
