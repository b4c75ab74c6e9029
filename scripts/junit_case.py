"""Writes one JUnit XML file with a single test case, for a check that `scripts/ruio test`
runs as a plain command (catkin_lint, sanitizers, fuzz_short), so that
scripts/count_test_results.py counts it with the gtests and rostests.

  junit_case.py OUT.xml NAME EXIT_CODE SECONDS LOG

A non-zero EXIT_CODE makes the case a failure whose text is the last 4000 characters of LOG.
"""
import argparse
from xml.sax.saxutils import escape, quoteattr


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter, epilog=__doc__)
    parser.add_argument("output", help="the JUnit XML file to write")
    parser.add_argument("name", help="test suite and test case name")
    parser.add_argument("exit_code", type=int, help="the check's exit code (0 = passed)")
    parser.add_argument("seconds", type=float, help="the check's wall time")
    parser.add_argument("log", help="the check's output, quoted in the failure message")
    args = parser.parse_args(argv)
    failed = args.exit_code != 0
    body = ""
    if failed:
        with open(args.log, errors="replace") as handle:
            tail = handle.read()[-4000:]
        body = f'<failure message="exit code {args.exit_code}">{escape(tail)}</failure>'
    name = quoteattr(args.name)
    with open(args.output, "w") as out:
        out.write(f'<?xml version="1.0"?>\n<testsuite name={name} tests="1" failures="{int(failed)}">'
                  f'<testcase classname="checks" name={name} time="{args.seconds:g}">{body}</testcase>'
                  "</testsuite>\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
