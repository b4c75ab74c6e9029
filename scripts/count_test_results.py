#!/usr/bin/env python3
"""Count the JUnit results `./scripts/ruio test` left under a test_results folder, against the
manifest of what must run (test/manifest.txt, scripts/test_manifest.py).

  count_test_results.py RESULTS [--manifest FILE] [--allowed-skips FILE]

Failed: a failure/error case; a result file of the manifest that is missing, unreadable or
holds no case (named); a result file the manifest does not list; a case gtest did not run
(DISABLED_: status="notrun"); a skip that test/allowed_skips.txt does not allow or that
gives no reason. Skipped: an allowed skip, listed with its reason. The wrapper case of each
rostest launch (rostest-*.xml) is not a test: it counts only when it fails (a test node that
crashed or wrote no result).
Prints one line per failed and per skipped case, then, last, `N passed, N failed, N skipped`.
Exit code 1 when anything failed or nothing passed (a silent suite is a failure).
"""
import argparse
import fnmatch
import pathlib
import re
import sys
import xml.etree.ElementTree as ET

REPO = pathlib.Path(__file__).resolve().parent.parent
sys.path.insert(0, str(REPO / "scripts"))
import test_manifest  # noqa: E402  (the manifest's reader)


def read_allowed_skips(path):
    """[(result file glob, case glob, reason)] of an allowed-skips file: FILE CASE REASON..."""
    rows = []
    if path and pathlib.Path(path).exists():
        for line in pathlib.Path(path).read_text().splitlines():
            if line.strip() and not line.startswith("#"):
                result, case, reason = line.split(None, 2)
                rows.append((result, case, reason.strip()))
    return rows


def skip_reason(case):
    """The reason of a skipped case (gtest: the message after its file:line), or None."""
    skipped = case.find("skipped")
    if skipped is None and case.get("result") != "skipped":
        return None
    text = (skipped.get("message") or skipped.text or "") if skipped is not None else ""
    lines = [s.strip() for s in text.strip().splitlines() if s.strip()]
    if lines and re.fullmatch(r"\S+:\d+", lines[0]):  # gtest: "file:line\nreason"
        lines = lines[1:]
    return " ".join(lines)


class Tally:
    def __init__(self):
        self.passed, self.failed, self.skipped = 0, [], []

    def fail(self, what):
        self.failed.append(what)


def count_file(tally, folder, rel, allowed):
    path = folder / rel
    try:
        root = ET.parse(path).getroot()
    except (ET.ParseError, OSError) as err:
        tally.fail(f"{rel}: unreadable result file ({err})")
        return
    wrapper = pathlib.PurePath(rel).name.startswith("rostest-")
    cases = list(root.iter("testcase"))
    if not cases and not wrapper:
        tally.fail(f"{rel}: no test case in the result file")
    for case in cases:
        name = f"{case.get('classname')}.{case.get('name')}"
        bad = case.find("failure") is not None or case.find("error") is not None
        reason = skip_reason(case)
        if bad:
            child = case.find("failure") if case.find("failure") is not None else case.find("error")
            message = " ".join((child.get("message") or "").split())[:400]
            tally.fail(f"{rel}: {name}" + (f" ({message})" if message else ""))
        elif wrapper:
            continue  # the launch's own case: passes whenever the test node's does
        elif case.get("status") == "notrun":
            tally.fail(f"{rel}: {name} not run (disabled)")
        elif reason is not None:
            ok = any(fnmatch.fnmatch(rel, f) and fnmatch.fnmatch(name, c) and reason.startswith(r)
                     for f, c, r in allowed)
            if ok:
                tally.skipped.append(f"{rel}: {name}: {reason}")
            else:
                tally.fail(f"{rel}: {name} skipped, not an allowed skip "
                           f"({reason or 'no reason given'}; test/allowed_skips.txt)")
        else:
            tally.passed += 1


def count(folder, manifest=None, allowed_skips=None):
    """A Tally of the results under folder; with a manifest, its result files must be there."""
    folder = pathlib.Path(folder)
    allowed = read_allowed_skips(allowed_skips)
    found = {p.relative_to(folder).as_posix() for p in folder.rglob("*.xml")}
    tally = Tally()
    if manifest is not None:
        listed = {result: (kind, name) for kind, name, result in test_manifest.read(manifest)}
        for rel in sorted(set(listed) - found):
            kind, name = listed[rel]
            tally.fail(f"{rel}: missing: the {kind} {name} did not run (no result file)")
        for rel in sorted(found - set(listed)):
            # a sanitizer abort's own case (scripts/sanitize_tests.sh) is counted below
            if not rel.endswith("_sanitizer.xml"):
                tally.fail(f"{rel}: not in {manifest} (scripts/test_manifest.py --write)")
    for rel in sorted(found):
        count_file(tally, folder, rel, allowed)
    return tally


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter, epilog=__doc__)
    parser.add_argument("results", nargs="?", default="build/build/test_results")
    parser.add_argument("--manifest", help="the result files that must be there (test/manifest.txt)")
    parser.add_argument("--allowed-skips", help="the skips allowed, with their reasons (test/allowed_skips.txt)")
    args = parser.parse_args(argv)
    tally = count(args.results, args.manifest, args.allowed_skips)
    for what in tally.skipped:
        print(f"SKIPPED: {what}")
    for what in tally.failed:
        print(f"FAILED: {what}")
    if tally.passed + len(tally.failed) == 0:
        print(f"no test results found under {args.results}")
    print(f"{tally.passed} passed, {len(tally.failed)} failed, {len(tally.skipped)} skipped")
    return 0 if not tally.failed and tally.passed > 0 else 1


if __name__ == "__main__":
    sys.exit(main())
