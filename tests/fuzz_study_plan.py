"""A mutation fuzzer for study plans (`./run.sh fuzz`): the seed plans in
tests/fuzz_seeds/study_plan are mutated (bytes flipped, inserted and cut, lines repeated and
swapped, plan keys, TOML tokens and extreme numbers spliced in, two plans crossed) and each
result is read, checked and expanded as `python -m omnicaster.study` does before it writes
anything: load_plan, Plan.check against the built package, Plan.runs. A plan must either load
or be refused with a PlanError (a ValueError) whose message starts with the file's name; any other
exception, or a run count above the plan's bound, is a finding: the input is kept in the findings
folder and the exit status is 1. No coverage guidance (pure Python: libFuzzer does not reach it),
so the dictionary carries the plan's vocabulary.
    usage: fuzz_study_plan.py SECONDS FINDINGS_DIR [SEED]"""

import os
import random
import shutil
import sys
import tempfile
import time
import traceback

import omnicaster
from omnicaster.study.plan import MAX_RUNS, PlanError, load_plan

HERE = os.path.dirname(os.path.abspath(__file__))
SEEDS = os.path.join(HERE, "fuzz_seeds", "study_plan")
DATA = os.path.join(HERE, "python", "data")  # short.toml, the scripts the seeds name

KEYS = ["robot", "scripts", "worlds", "faults", "grid", "random", "plot", "samples", "seed",
        "drive", "steer", '"geometry.caster_offset"', '"geometry.wheel_radius"',
        '"geometry.count"', '"mass.platform"', '"motors.drive.gear_ratio"', '"limits.steer_rate"',
        '"motors.enabled"']
NUMBERS = ["nan", "inf", "-inf", "1e308", "-1e308", "0", "-1", "1", "2", "1e-300", "9999999",
           "1_000_000", "0x10", "1.0e", "2000-01-01", "true"]
VALUES = NUMBERS + [
    '"paper-4"', '"xr4000"', '"../../etc/passwd"', '"/dev/zero"', '"short.toml"', '"flat"',
    '"wet-floor"', '"nonexistent"', "[]", "[[]]", "[0.01, 0.01]", "[1, 2, 3, 4, 5, 6, 7, 8]",
    "{drive = [0, 1.05]}", "{steer = [9, 1]}", "{drive = [-1, 1]}", '"sim_seconds"',
    '"twist_rms_error.linear"', '["a", "b"]']
TOKENS = KEYS + VALUES + ["[grid]", "[random]", "[grid.geometry]", "[[grid]]", "=", "[", "]",
                          "{", "}", ",", '"', "'", "\n", "#", ".", "\x00", "\xff", "\u00e9"]


def mutate(rng, text, other):
    for _ in range(rng.choice((1, 1, 1, 2, 2, 3, 6))):
        kind = rng.randrange(8)
        pos = rng.randint(0, len(text))
        if kind == 0 and text:  # flip a character
            i = rng.randrange(len(text))
            text = text[:i] + chr(rng.randrange(1, 256)) + text[i + 1:]
        elif kind == 1:  # a token
            text = text[:pos] + rng.choice(TOKENS) + text[pos:]
        elif kind == 2 and text:  # cut a span
            end = min(len(text), pos + rng.randint(1, 40))
            text = text[:pos] + text[end:]
        elif kind in (3, 4):  # repeat or swap lines
            lines = text.split("\n")
            i, j = rng.randrange(len(lines)), rng.randrange(len(lines))
            if kind == 3:
                lines.insert(j, lines[i])
            else:
                lines[i], lines[j] = lines[j], lines[i]
            text = "\n".join(lines)
        elif kind == 5:  # a number replaced
            digits = [i for i, c in enumerate(text) if c.isdigit()]
            if digits:
                i = rng.choice(digits)
                text = text[:i] + rng.choice(NUMBERS) + text[i + 1:]
        elif kind == 6:  # cross with another plan
            cut = rng.randint(0, len(other))
            text = text[:pos] + other[cut:]
        else:  # a line of the vocabulary
            line = f"{rng.choice(KEYS)} = {rng.choice(VALUES)}\n"
            text = text[:pos] + line + text[pos:]
    return text


def one(path, text):
    """(why the plan misbehaves or None, whether it was accepted): a plan behaves when it loads
    and expands, or is refused as it should be."""
    with open(path, "w", encoding="utf-8", errors="surrogateescape") as f:
        f.write(text)
    try:
        plan = load_plan(path)
        plan.check(omnicaster, omnicaster.asset_dir())
        runs = plan.runs(omnicaster.asset_dir())
    except PlanError as e:
        if not str(e).startswith(path):
            return f"a PlanError that does not name the file: {e}", False
        if "\n" in str(e):
            return f"a PlanError of more than one line: {e!r}", False
        return None, False
    except Exception:  # noqa: BLE001 - anything else is what the fuzzer looks for
        return traceback.format_exc(), False
    if len(runs) > MAX_RUNS:
        return f"{len(runs)} runs, above the bound of {MAX_RUNS}", True
    return None, True


def main():
    seconds, findings = float(sys.argv[1]), sys.argv[2]
    rng = random.Random(int(sys.argv[3]) if len(sys.argv) > 3 else 1)
    seeds = [open(os.path.join(SEEDS, n), encoding="utf-8").read() for n in sorted(os.listdir(SEEDS))]
    work = tempfile.mkdtemp(prefix="omnicaster_fuzz_plan_")
    shutil.copy(os.path.join(DATA, "short.toml"), work)  # the scripts the seeds name
    path = os.path.join(work, "plan.toml")
    end, runs, accepted, found = time.monotonic() + seconds, 0, 0, 0
    try:
        while time.monotonic() < end:
            text = mutate(rng, rng.choice(seeds), rng.choice(seeds))
            problem, ok = one(path, text)
            runs, accepted = runs + 1, accepted + ok
            if problem is not None:
                found += 1
                os.makedirs(findings, exist_ok=True)
                with open(os.path.join(findings, f"plan-{found}.toml"), "w",
                          encoding="utf-8", errors="surrogateescape") as f:
                    f.write(text)
                print(f"fuzz_study_plan: finding {found}:\n{problem}", file=sys.stderr)
    finally:
        shutil.rmtree(work)
    print(f"fuzz_study_plan: {runs} plans ({accepted} accepted) in {seconds:g} s, {found} findings")
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main())
