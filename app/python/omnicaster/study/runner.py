"""One run of a study, in whichever process runs it (this one, a pool's, a Dask worker's): the
Simulation to the script's end, and the summary's figures as one row; or a route's plan, and its
figures."""

import math

# The summary's figures in every row, by their `simulate --json` paths (wall time is left out:
# a row is the same wherever it runs).
FIGURES = [
    "sim_seconds", "steps",
    "twist_rms_error.linear", "twist_rms_error.angular",
    "odometry_error.position", "odometry_error.heading", "odometry_residual_rms",
    "max_slip_speed", "max_grip_use", "min_normal_force", "max_normal_force",
    "wheel_lift_seconds", "internal_force_rms", "internal_force_max",
    "max_drive_torque", "max_steer_torque", "torque_squared_integral", "absolute_power_integral",
    "kinetic_energy_relative_error", "suspension_kinetic_energy_max",
    "fault_isolation.suspect",
    "duty.electrical_energy", "duty.peak_electrical_power",
    "duty.drive_peak_torque", "duty.steer_peak_torque", "duty.time_above_continuous",
    "state_hash",
]


# A route study's figures in every row: the plan's time [s], its least clearance to an obstacle
# [m] (empty without obstacles) and its path's length [m].
PLAN_FIGURES = ["plan_time", "plan_min_clearance", "plan_length"]


def _at(summary, path):
    value = summary
    for part in path.split("."):
        value = value[part]
    return value


def figures(summary):
    """The row's figures from a summary (the duty's per joint kind: the largest over joints)."""
    joints = summary["duty"]["joints"]
    derived = {
        "duty.drive_peak_torque": max(j["peak_torque"] for j in joints if j["joint"].startswith("drive")),
        "duty.steer_peak_torque": max(j["peak_torque"] for j in joints if j["joint"].startswith("steer")),
        "duty.time_above_continuous": (
            None if all(j["time_above_continuous"] is None for j in joints)
            else max(j["time_above_continuous"] or 0.0 for j in joints)),
    }
    out = {}
    for name in FIGURES:
        value = derived[name] if name in derived else _at(summary, name)
        if isinstance(value, float) and not math.isfinite(value):
            value = None
        out[name] = value
    return out


def run_one(spec):
    """The figures of one run, or its error: never raises for the run's own failure (a bad
    override, a divergence), so that the study goes on."""
    import omnicaster

    if "route" in spec:
        try:
            robot = omnicaster.Robot.load(spec["robot"], spec["overrides"] or None)
            plan = omnicaster.plan(spec["route"], robot=robot, world=spec["world"])
            clearance = plan["min_clearance"]
            row = {"plan_time": plan["time"],
                   "plan_min_clearance": (clearance if clearance is not None and
                                          math.isfinite(clearance) else None),
                   "plan_length": sum(p["length"] for p in plan["pieces"]), "error": ""}
        except ValueError as e:
            row = {name: None for name in PLAN_FIGURES}
            row["error"] = str(e).splitlines()[0] if str(e) else type(e).__name__
        return row
    try:
        faults = {k: tuple(v) for k, v in spec["fault"].items()} or None
        sim = omnicaster.Simulation(spec["script"], robot=spec["robot"], world=spec["world"],
                                    overrides=spec["overrides"] or None, faults=faults,
                                    telemetry_every=0)
        sim.run()
        row = figures(sim.summary())
        row["error"] = ""
    except (ValueError, RuntimeError) as e:
        row = {name: None for name in FIGURES}
        row["error"] = str(e).splitlines()[0] if str(e) else type(e).__name__
    return row
