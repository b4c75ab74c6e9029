#!/usr/bin/env python3
"""One sample pipeline: fails when the node (src/ros, src/nodes, include/reset_uio/ros), the
tools (src/tools: replay) or the sampled simulation use the pipeline's parts directly (the
held input, the u/y wait or its hold queue, the followers' follow()) instead of
SamplePipeline (include/reset_uio/core/pipeline/sample_pipeline.h). Comments are ignored.
usage: check_one_pipeline.py [REPO]   (exit 0: clean; 1: each use listed)"""
import pathlib
import re
import sys

PARTS = [
    (re.compile(r'#include\s+"reset_uio/core/(held_input|input_sync|hold_queue)\.h"'), "includes a pipeline part"),
    (re.compile(r"\b(HeldInput|InputSynchronizer|HoldQueue)\b"), "uses a pipeline part"),
    (re.compile(r"(\.|->)\s*follow\s*\("), "runs a follower itself (KalmanBaselines/DiagnosisOutputs::follow)"),
]
CHECKED = ["src/ros", "src/nodes", "include/reset_uio/ros", "src/tools",
           "src/core/simulation/sampled_simulation.cpp", "include/reset_uio/core/simulation/sampled_simulation.h"]


def code(line):
    """The line without its // comment (string literals here hold no //)."""
    return line.split("//", 1)[0]


def files(repo):
    for entry in CHECKED:
        path = repo / entry
        if path.is_file():
            yield path
        elif path.is_dir():
            yield from sorted(p for p in path.rglob("*") if p.suffix in (".cpp", ".h"))


def main():
    repo = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else pathlib.Path(__file__).resolve().parents[1])
    found, checked = [], 0
    for path in files(repo):
        checked += 1
        in_block = False
        for number, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
            if in_block:
                if "*/" not in line:
                    continue
                line, in_block = line.split("*/", 1)[1], False
            if "/*" in line and "*/" not in line.split("/*", 1)[1]:
                line, in_block = line.split("/*", 1)[0], True
            text = code(line)
            for pattern, what in PARTS:
                if pattern.search(text):
                    found.append(f"{path.relative_to(repo)}:{number}: {what}: {line.strip()}")
    for f in found:
        print(f)
    if checked == 0:
        print(f"no files to check under {repo}")
        return 1
    print(f"{len(found)} direct uses of the pipeline's parts in {checked} files "
          f"({'FAIL: use SamplePipeline' if found else 'ok: one sample pipeline'})")
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main())
