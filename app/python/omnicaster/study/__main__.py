"""python3 -m omnicaster.study PLAN.toml --out DIR [--workers N | --scheduler ADDRESS] [--resume]"""

import argparse
import sys

from . import Interrupted, PlanError, run


def main(argv=None):
    parser = argparse.ArgumentParser(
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
        print(f"omnicaster.study: {e}", file=sys.stderr)
        return 130
    except (PlanError, ValueError) as e:
        print(f"omnicaster.study: {e}", file=sys.stderr)
        return 2
    failed = sum(1 for r in rows if r["error"])
    print(f"{len(rows)} runs in {args.out}/results.csv ({failed} failed), plot in "
          f"{args.out}/plot.png")
    return 0


if __name__ == "__main__":
    sys.exit(main())
