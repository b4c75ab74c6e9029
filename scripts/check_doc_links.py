#!/usr/bin/env python3
"""Every relative link of README.md and doc/ resolves: the file (or folder) exists and a
#anchor names a heading of the target page, as GitHub makes them.

   check_doc_links.py [REPO]     exit 0: all resolve; 1: broken links, listed (file:line)

Checked: inline links and images `[text](target)` / `![alt](target)` outside code spans and
fenced blocks, in README.md and every .md under doc/; the pages they point to are read for
their anchors (bench/RESULTS.md too). Not checked: http(s)/mailto links (no network here).
doc/README.md must list every page of doc/ (the index, one line per page).
Anchors: GitHub's rule: the heading's text (code spans and link texts kept, markup dropped),
lower-cased, every character but letters, marks, digits, '_', '-' and ' ' removed, spaces turned
into '-', a repeated anchor suffixed -1, -2, ...; <a name="..."> / id="..." count too.
"""
import pathlib
import re
import sys
import unicodedata

LINK = re.compile(r"!?\[(?:[^\[\]]|\[[^\]]*\])*\]\(\s*<?([^)\s>]+)>?(?:\s+\"[^\"]*\")?\s*\)")
FENCE = re.compile(r"^\s*(```|~~~)")


def prose_lines(text):
    """(line number, line with code spans blanked) outside fenced code blocks."""
    fenced = False
    for number, line in enumerate(text.split("\n"), 1):
        if FENCE.match(line):
            fenced = not fenced
            continue
        if not fenced:
            yield number, re.sub(r"(`+)(?:(?!\1).)+?\1", lambda m: " " * len(m.group(0)), line)


def slug(heading):
    text = re.sub(r"!?\[([^\]]*)\]\([^)]*\)", r"\1", heading)  # a link: its text
    text = re.sub(r"<[^>]+>", "", text).replace("`", "").replace("*", "")
    text = text.strip().lower()
    kept = "".join(c for c in text if c in " -_" or unicodedata.category(c)[0] in "LMN")
    return kept.replace(" ", "-")


def anchors(path, cache={}):
    if path not in cache:
        seen, found = {}, set()
        fenced = False
        for line in path.read_text(errors="replace").split("\n"):
            if FENCE.match(line):
                fenced = not fenced
                continue
            if fenced:
                continue
            m = re.match(r"^#{1,6}\s+(.*?)\s*#*\s*$", line)
            if m:
                base = slug(m.group(1))
                n = seen.get(base, 0)
                seen[base] = n + 1
                found.add(base if n == 0 else f"{base}-{n}")
            found.update(re.findall(r"<a\s+(?:name|id)=\"([^\"]+)\"", line))
        cache[path] = found
    return cache[path]


def check_page(repo, page):
    broken = []
    for number, line in prose_lines(page.read_text(errors="replace")):
        for m in LINK.finditer(line):
            target = m.group(1)
            if re.match(r"^[a-zA-Z][a-zA-Z0-9+.-]*:", target):
                continue  # http:, https:, mailto:
            file_part, _, anchor = target.partition("#")
            dest = (page.parent / file_part).resolve() if file_part else page.resolve()
            where = f"{page.relative_to(repo)}:{number}: ({target})"
            try:
                dest.relative_to(repo.resolve())
            except ValueError:
                broken.append(f"{where} leaves the repository")
                continue
            if not dest.exists():
                broken.append(f"{where} no such file")
            elif anchor and dest.suffix == ".md" and anchor not in anchors(dest):
                broken.append(f"{where} no heading makes the anchor #{anchor} in {dest.relative_to(repo.resolve())}")
            elif anchor and dest.suffix != ".md" and not re.fullmatch(r"L\d+(-L\d+)?", anchor):
                broken.append(f"{where} an anchor into a file that is not Markdown")
    return broken


def check_index(repo):
    index = repo / "doc" / "README.md"
    if not index.exists():
        return ["doc/README.md: missing (the index of doc/)"]
    listed = set()
    for _, line in prose_lines(index.read_text()):
        for m in LINK.finditer(line):
            listed.add((index.parent / m.group(1).partition("#")[0]).resolve())
    pages = [p for p in sorted((repo / "doc").rglob("*.md")) if p != index]
    return [f"doc/README.md: does not list {p.relative_to(repo)}" for p in pages if p.resolve() not in listed]


def main():
    repo = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else pathlib.Path(__file__).resolve().parent.parent)
    pages = [repo / "README.md"] + sorted((repo / "doc").rglob("*.md"))
    broken = []
    for page in pages:
        broken += check_page(repo, page)
    broken += check_index(repo)
    for line in broken:
        print("check_doc_links: " + line)
    print(f"check_doc_links: {len(pages)} pages, " + (f"{len(broken)} broken" if broken else "every relative link resolves"))
    return 1 if broken else 0


if __name__ == "__main__":
    sys.exit(main())
