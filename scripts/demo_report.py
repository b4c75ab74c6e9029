"""The two reports of scripts/demo.sh, from the files the demo wrote:

  demo_report.py table SIMULATE.json...   the offline Table tble-ISE: one row per
                                          `ruio_design simulate --json` output (its law),
                                          the C-UIO row from the last one, the paper's numbers
  demo_report.py check SUMMARY.json       "demo: OK" when the live run (plot_run.py
                                          --summary-json) recorded estimates and resets;
                                          exit code 1 otherwise
"""
import argparse
import json
import math
import sys

# Table tble-ISE of the paper: first reset (s) / ||e||_2 / settling time (s) per reset law.
PAPER_TBLE_ISE = {1: "0.236 / 5.1992 / 3.356", 2: "0.182 / 4.8050 / 3.106",
                  3: "0.193 / 5.1783 / 4.229", 4: "0.148 / 4.3270 / 3.071"}
PAPER_CUIO = "- / 8.1944 / 6.715"


def load(path):
    with open(path) as handle:
        return json.load(handle)


def table(paths):
    print("  law  first reset (s)   ||e||_2   settling (s)   paper: first reset / ||e||_2 / settling")
    baseline = None
    for path in paths:
        run = load(path)
        reset, baseline = run["reset"], run["baseline"]
        first = reset["first_reset_time"]
        print("  %d    %9.3f       %8.4f   %8.3f       %s" % (
            reset["law"], math.nan if first is None else first, reset["l2_norm"],
            reset["settling_time"], PAPER_TBLE_ISE.get(reset["law"], "-")))
    if baseline is not None:
        print("  C-UIO        -         %8.4f   %8.3f       paper: %s" % (
            baseline["l2_norm"], baseline["settling_time"], PAPER_CUIO))
    return 0


def check(path):
    summary = load(path)
    ok = summary["samples"] > 0 and summary["reset"]["reset_count"] > 0
    print("\ndemo: OK (estimates and resets recorded)" if ok else "\ndemo: FAILED: no estimates or no resets")
    return 0 if ok else 1


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter, epilog=__doc__)
    sub = parser.add_subparsers(dest="command", required=True)
    sub.add_parser("table", help="the offline Table tble-ISE").add_argument("runs", nargs="+")
    sub.add_parser("check", help="did the live run record estimates and resets").add_argument("summary")
    args = parser.parse_args(argv)
    return table(args.runs) if args.command == "table" else check(args.summary)


if __name__ == "__main__":
    sys.exit(main())
