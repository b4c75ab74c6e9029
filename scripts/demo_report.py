"""The two reports of scripts/demo.sh, from the files the demo wrote:

  demo_report.py table SIMULATE.json...   the offline Table tble-ISE: one row per
                                          `ruio_design simulate --json` output (its law),
                                          the C-UIO row from the last one, the paper's numbers;
                                          a run started from y(0) (start.x_hat0_mode
                                          from_output) is a row of its own, with its C-UIO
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


def from_output(run):
    return run.get("start", {}).get("x_hat0_mode") == "from_output"


def table(paths):
    print("  law  first reset (s)   ||e||_2   settling (s)   paper: first reset / ||e||_2 / settling")
    runs = [load(path) for path in paths]
    paper = [run for run in runs if not from_output(run)]
    for run in paper:
        reset = run["reset"]
        first = reset["first_reset_time"]
        print("  %d    %9.3f       %8.4f   %8.3f       %s" % (
            reset["law"], math.nan if first is None else first, reset["l2_norm"],
            reset["settling_time"], PAPER_TBLE_ISE.get(reset["law"], "-")))
    if paper:
        baseline = paper[-1]["baseline"]
        print("  C-UIO        -         %8.4f   %8.3f       paper: %s" % (
            baseline["l2_norm"], baseline["settling_time"], PAPER_CUIO))
    for run in runs:
        if not from_output(run):
            continue
        reset, baseline, first = run["reset"], run["baseline"], run["reset"]["first_reset_time"]
        print("  x_hat(0) from y(0) = %s (not in the paper; the live run's offline twin):" % (
            ", ".join("%g" % value for value in run["start"]["x_hat0"])))
        print("  %d    %9.3f       %8.4f   %8.3f" % (
            reset["law"], math.nan if first is None else first, reset["l2_norm"], reset["settling_time"]))
        print("  C-UIO        -         %8.4f   %8.3f" % (baseline["l2_norm"], baseline["settling_time"]))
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
