"""omnicaster: kinematics, dynamics and simulation of bases driven by powered offset casters.

The model in Python (app/python/README.md): robots, worlds and demo scripts as the command line
reads them; the analyses of `analyze`, `sweep polar` and `design`; a Simulation stepped from
Python with its telemetry, its summary and its frames; routes planned as `plan` does; parameter
studies in omnicaster.study.
Bad input raises ValueError with the command line's one-line message.
"""

import os as _os

from . import _paths

# the robots, demos and worlds (an OMNICASTER_ASSETS already set wins)
if not _os.environ.get("OMNICASTER_ASSETS"):
    _os.environ["OMNICASTER_ASSETS"] = _paths.ASSETS

from ._omnicaster import (  # noqa: E402  (after the assets are known)
    Robot,
    Script,
    Simulation,
    World,
    analyze,
    design_search,
    ellipses,
    ellipsoids,
    forward_jacobian,
    forward_kinematics,
    inertias,
    inverse_jacobian,
    inverse_kinematics,
    plan,
    polar_sweep,
)
from ._script import script_from_dict, script_from_trajectory  # noqa: E402

__all__ = [
    "Robot", "World", "Script", "Simulation", "analyze", "capacity", "internal_forces",
    "inverse_jacobian", "inverse_kinematics", "forward_jacobian", "forward_kinematics",
    "inertias", "ellipses", "ellipsoids", "polar_sweep", "design_search", "simulate", "plan",
    "asset_dir",
]

Script.from_dict = staticmethod(script_from_dict)
Script.from_trajectory = staticmethod(script_from_trajectory)


def asset_dir():
    """The folder of the shipped robots/, demos/ and worlds/."""
    return _os.environ["OMNICASTER_ASSETS"]


def capacity(robot, *, twist=None, world="flat", **steer):
    """The capacity sets (velocity, wrench, acceleration; slopes) at a steering configuration:
    `analyze --capacity`'s `capacity` object. `steer`: one of steer, steer_deg, heading,
    heading_deg; at rest unless `twist` is given."""
    return analyze(robot, twist=twist, world=world, capacity=True, **steer)["capacity"]


def internal_forces(robot, wrench, *, truss_tensions=None, world="flat", **steer):
    """The joint torques, contact forces, truss tensions and internal force of each torque law
    for `wrench` (FX, FY, MZ in {B}): `analyze --wrench`'s `torque_distribution`."""
    return analyze(robot, wrench=wrench, truss_tensions=truss_tensions, world=world,
                   **steer)["torque_distribution"]


def simulate(script, *, robot=None, world=None, overrides=None, faults=None, controller=None):
    """Plays `script` to its end and returns the summary (the keys of `simulate --json`)."""
    sim = Simulation(script, robot=robot, world=world, overrides=overrides, faults=faults,
                     controller=controller, telemetry_every=0)
    sim.run()
    return sim.summary()
