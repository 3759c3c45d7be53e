"""python3 -m omnicaster.study PLAN.toml --out DIR [--workers N | --scheduler ADDRESS] [--resume]

Exit codes: 0 done (failed runs included), 2 bad input, 1 a study that could not start or go on,
130 interrupted; anything but 0 with one line on stderr."""

import argparse
import sys

from . import Interrupted, PlanError, StudyError, _one_line, run


class _Parser(argparse.ArgumentParser):
    def error(self, message):  # one line, as every other message (argparse adds the usage)
        self.exit(2, f"omnicaster.study: {message} (--help for the usage)\n")


def main(argv=None):
    parser = _Parser(
        prog="python3 -m omnicaster.study",
        description="Run every run of a study plan; one row of DIR/results.csv per run.")
    parser.add_argument("plan", help="the plan (TOML)")
    parser.add_argument("--out", required=True, help="the output folder (results.csv, plot.png)")
    where = parser.add_mutually_exclusive_group()
    where.add_argument("--workers", type=int, help="processes of a local pool (1: this one; "
                       "default: the machine's cores)")
    where.add_argument("--scheduler", help="a Dask scheduler's address, tcp://HOST:PORT")
    parser.add_argument("--resume", action="store_true",
                        help="keep the rows already in results.csv and run only the rest")
    args = parser.parse_args(argv)
    try:
        rows = run(args.plan, args.out, workers=args.workers, scheduler=args.scheduler,
                   resume=args.resume)
    except Interrupted as e:
        return _fail(e, 130)
    except KeyboardInterrupt:  # outside the runs: before them nothing is written, after them
        # results.csv is complete
        return _fail("interrupted", 130)
    except (PlanError, ValueError) as e:
        return _fail(e, 2)
    except (StudyError, OSError) as e:
        return _fail(e, 1)
    failed = sum(1 for r in rows if r["error"])
    print(f"{len(rows)} runs in {args.out}/results.csv ({failed} failed), plot in "
          f"{args.out}/plot.png")
    return 0


def _fail(e, code):
    print(f"omnicaster.study: {_one_line(e)}", file=sys.stderr)
    return code


if __name__ == "__main__":
    sys.exit(main())
