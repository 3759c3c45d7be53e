"""A demo script built in Python: a dict (events as dicts) written as the TOML the command line
reads, then parsed by it, so that every check and message is the command line's."""

import json
import math
import numbers
import os
import re

_BARE_KEY = re.compile(r"^[A-Za-z0-9_-]+$")


def _key(k):
    k = str(k)
    return k if _BARE_KEY.match(k) else json.dumps(k)


def _value(v, where):
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, numbers.Integral):
        return str(int(v))
    if isinstance(v, numbers.Real):
        x = float(v)
        if math.isnan(x):
            return "nan"
        if math.isinf(x):
            return "inf" if x > 0 else "-inf"
        return repr(x)
    if isinstance(v, str):
        return json.dumps(v)
    if isinstance(v, dict):
        return "{ " + ", ".join(f"{_key(k)} = {_value(x, where)}" for k, x in v.items()) + " }"
    if hasattr(v, "__iter__"):
        return "[" + ", ".join(_value(x, where) for x in v) + "]"
    raise ValueError(f"{where}: a {type(v).__name__} has no TOML form")


def script_to_toml(spec):
    """The TOML text of a script dict: top-level keys, then `events` (or `event`) as [[event]]
    and `samples` (or `sample`) as [[sample]] tables."""
    if not isinstance(spec, dict):
        raise ValueError("script: expected a dict of the script's keys")
    lines = []
    tables = {"event": [], "sample": []}
    for k, v in spec.items():
        if k in ("events", "event", "samples", "sample"):
            if not isinstance(v, (list, tuple)) or not all(isinstance(e, dict) for e in v):
                raise ValueError(f"script[{k}]: expected a list of dicts, one per table")
            tables[k.rstrip("s")].extend(v)
        else:
            lines.append(f"{_key(k)} = {_value(v, f'script[{k}]')}")
    for name, rows in tables.items():
        for i, e in enumerate(rows):
            lines.append("")
            lines.append(f"[[{name}]]")
            for k, v in e.items():
                lines.append(f"{_key(k)} = {_value(v, f'script.{name}s[{i}][{k}]')}")
    return "\n".join(lines) + "\n"


def script_from_dict(spec, directory=None):
    """A Script from a dict such as {"robot": "paper-4", "duration": 4.0, "events": [{"t": 0,
    "twist": [0.3, 0, 0]}]}; a relative robot path is taken from `directory` (default: the
    current folder). Errors name the generated text's line and the field."""
    from ._omnicaster import Script

    return Script.parse(script_to_toml(spec), "<python script>", directory or os.getcwd())


def script_from_trajectory(robot, t, pose=None, *, pose_deg=None, twist=None, acceleration=None,
                           duration=None, controller=None, world=None, events=None,
                           directory=None):
    """A Script whose motion is a trajectory (README.md, Trajectories) from arrays: the sample
    times `t` (n), the poses (n x 3: x, y [m] and theta [rad] as `pose`, or in degrees as
    `pose_deg`) in the world frame, optionally the twists (n x 3, in {B}) and their rates
    `acceleration` (n x 3). `duration` defaults to the last time; `events` (dicts) may add
    camera, panels, captions or sets. Every check is the script file's."""
    import numpy as np

    times = np.asarray(t, dtype=float).reshape(-1)
    if (pose is None) == (pose_deg is None):
        raise ValueError("trajectory: give pose (theta in rad) or pose_deg (theta in degrees)")
    poses = np.asarray(pose if pose is not None else pose_deg, dtype=float)
    if poses.shape != (times.size, 3):
        raise ValueError(f"trajectory: pose: expected shape ({times.size}, 3), got shape "
                         f"{tuple(poses.shape)}")
    if pose is not None:
        poses = np.column_stack([poses[:, 0], poses[:, 1], np.degrees(poses[:, 2])])
    extra = {}
    for name, value in (("twist", twist), ("acceleration", acceleration)):
        if value is None:
            continue
        array = np.asarray(value, dtype=float)
        if array.shape != (times.size, 3):
            raise ValueError(f"trajectory: {name}: expected shape ({times.size}, 3), got shape "
                             f"{tuple(array.shape)}")
        extra[name] = array
    samples = []
    for i, ti in enumerate(times):
        row = {"t": float(ti), "pose": [float(x) for x in poses[i]]}
        for name, array in extra.items():
            row[name] = [float(x) for x in array[i]]
        samples.append(row)
    spec = {"robot": robot, "duration": float(duration if duration is not None else times[-1])}
    if controller is not None:
        spec["controller"] = controller
    if world is not None:
        spec["world"] = world
    if events:
        spec["events"] = list(events)
    spec["samples"] = samples
    return script_from_dict(spec, directory)
