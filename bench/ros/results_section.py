#!/usr/bin/env python3
"""Replace (or append) one '## TITLE' section of bench/RESULTS.md, keeping every other section.
   results_section.py RESULTS.md TITLE BODY_FILE
   results_section.py --carry OLD.md NEW.md TITLE...   copy those sections of OLD into NEW"""
import os
import re
import sys


def split(text):
    """-> (preamble, [(title, block)]) on '## ' headings."""
    parts = re.split(r"(?m)^(?=## )", text)
    pre, secs = parts[0], []
    for p in parts[1:]:
        secs.append((p.splitlines()[0][3:].strip(), p))
    return pre, secs


def put(text, title, body):
    pre, secs = split(text)
    block = f"## {title}\n\n{body.rstrip()}\n\n"
    for i, (t, _) in enumerate(secs):
        if t == title:
            secs[i] = (t, block)
            break
    else:
        if secs and not secs[-1][1].endswith("\n\n"):
            secs[-1] = (secs[-1][0], secs[-1][1].rstrip("\n") + "\n\n")
        if not secs and pre and not pre.endswith("\n\n"):
            pre = pre.rstrip("\n") + "\n\n"
        secs.append((title, block))
    return pre + "".join(b for _, b in secs)


if sys.argv[1] == "--carry":
    old, new, titles = sys.argv[2], sys.argv[3], sys.argv[4:]
    if not os.path.exists(old):
        sys.exit(0)
    _, old_secs = split(open(old).read())
    text = open(new).read()
    for t, b in old_secs:
        if t in titles:
            text = put(text, t, b.split("\n", 1)[1].strip("\n"))
    open(new, "w").write(text)
else:
    path, title, body = sys.argv[1], sys.argv[2], open(sys.argv[3]).read()
    text = open(path).read() if os.path.exists(path) else "# reset_uio benchmark results\n\n"
    open(path + ".tmp", "w").write(put(text, title, body))
    os.replace(path + ".tmp", path)
