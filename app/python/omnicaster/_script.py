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
    """The TOML text of a script dict: top-level keys, then `events` (or `event`) as [[event]]."""
    if not isinstance(spec, dict):
        raise ValueError("script: expected a dict of the script's keys")
    lines = []
    events = []
    for k, v in spec.items():
        if k in ("events", "event"):
            if not isinstance(v, (list, tuple)) or not all(isinstance(e, dict) for e in v):
                raise ValueError(f"script[{k}]: expected a list of dicts, one per event")
            events.extend(v)
        else:
            lines.append(f"{_key(k)} = {_value(v, f'script[{k}]')}")
    for i, e in enumerate(events):
        lines.append("")
        lines.append("[[event]]")
        for k, v in e.items():
            lines.append(f"{_key(k)} = {_value(v, f'script.events[{i}][{k}]')}")
    return "\n".join(lines) + "\n"


def script_from_dict(spec, directory=None):
    """A Script from a dict such as {"robot": "paper-4", "duration": 4.0, "events": [{"t": 0,
    "twist": [0.3, 0, 0]}]}; a relative robot path is taken from `directory` (default: the
    current folder). Errors name the generated text's line and the field."""
    from ._omnicaster import Script

    return Script.parse(script_to_toml(spec), "<python script>", directory or os.getcwd())
