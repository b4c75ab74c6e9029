"""Writes one JUnit XML file with a single test case, for a check that `scripts/ruio test`
runs as a plain command (catkin_lint, sanitizers, fuzz_short), so that
scripts/count_test_results.py counts it with the gtests and rostests.

  junit_case.py OUT.xml NAME EXIT_CODE SECONDS LOG

A non-zero EXIT_CODE makes the case a failure whose text is the last 4000 characters of LOG;
when LOG is a make log, the message names the targets that failed to build and their first
compiler error (a rostest source that does not compile is named, not just "exit code 2").
"""
import argparse
import re
from xml.sax.saxutils import escape, quoteattr


def failed_targets(log):
    """'TARGET (first error)' for each target make reports as failed in the log text."""
    targets = {}
    for m in re.finditer(r"^make\[\d+\]: \*\*\* \[\S*?CMakeFiles/([^/\s]+)\.dir/", log, re.MULTILINE):
        targets.setdefault(m.group(1), None)
    for name in targets:
        err = re.search(rf"^(\S*{re.escape(name)}\S*:\d+:\d+: (?:fatal )?error: .*)$", log, re.MULTILINE)
        targets[name] = err.group(1) if err else None
    return [f"{t} ({e})" if e else t for t, e in targets.items()]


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
            text = handle.read()
        message = f"exit code {args.exit_code}"
        targets = failed_targets(text)
        if targets:
            message += "; failed to build: " + ", ".join(targets)
        body = f'<failure message={quoteattr(message)}>{escape(text[-4000:])}</failure>'
    name = quoteattr(args.name)
    with open(args.output, "w") as out:
        out.write(f'<?xml version="1.0"?>\n<testsuite name={name} tests="1" failures="{int(failed)}">'
                  f'<testcase classname="checks" name={name} time="{args.seconds:g}">{body}</testcase>'
                  "</testsuite>\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
