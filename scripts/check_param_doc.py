#!/usr/bin/env python3
"""The parameter reference (doc/parameters.md) against the code, so the two cannot drift.

   check_param_doc.py [REPO]     exit 0: every key agrees; 1: a difference, listed; 2: the
                                 sources or the page could not be read as expected

The keys are taken from the C++ readers, not from a list kept here: the functions that parse a
node's private params (found by name anywhere under src/, so a file move does not matter) are
scanned for `readX(node, "key", ...)`, `node["key"]`, `requireKey(node, "key", ...)`,
`parseX(node, "key", ...)`, the literal key lists of `withParamFiles(params, {...})` and
`for (... : {"a", "b"}) ... node[key]`, and the KnownKeys table a `rejectUnknownKeys` names;
a YAML variable assigned from `root["tf"]` reads `tf/...`. What this script knows is only which functions read a node's params (READERS) and
where nested entries sit (ENTRY_PREFIX); a new reader called from the node's parser on its
param tree and not listed here is an error too ("not scanned"). dynamic_reconfigure's names come
from cfg/ResetUIO.cfg (`gen.add("name", ...)`); the page marks them "yes" in its
`reconfigure` column.

The page: under `## reset_uio_node` and `## plant_sim_node`, a table whose first cell holds the
param names in backticks, `a/{b, c}` meaning a/b and a/c. Other pages may repeat a few params
for their topic in a table headed `| param | ...`: each name there must be a key the node reads.
"""
import pathlib
import re
import sys

# The node's parser and every function it hands (part of) its param tree to.
READERS = {
    "reset_uio_node": {
        "top": "parseNodeConfig",
        "scan": ["parseNodeConfig", "observerSections", "parseTf", "parseMarkers", "checkDesign",
                 "parseEstimatorOptions", "readResetFloor", "readNoiseSigma", "parseDiagnosisOptions",
                 "parseResidualDetectorOptions", "parseInputSources", "parseEntry"],
        # called on the param tree but reading no param of its own name: the observer sections'
        # format is the observer file's (doc/design.md, Files), the rest are value readers
        "leaf": ["parseObserverConfig", "withParamFiles", "readInitialEstimate", "readFrame",
                 "readIndices", "readQueueSize"],
    },
    "plant_sim_node": {
        "top": "PlantSimNode::PlantSimNode",
        "scan": ["PlantSimNode::PlantSimNode", "plantFrom", "parseLinearSystem",
                 "parseFaultInjector", "parseFault"],
        "leaf": ["withParamFiles", "paramTree", "loadPlantConfig", "parseSignalGenerator"],
    },
}
# Functions that read one entry of a list or a map given by their caller.
ENTRY_PREFIX = {
    "parseEntry": ["y_sources[]/", "u_sources[]/"],
    "parseFault": ["actuator_fault/", "sensor_fault/"],
}
VALUE_READERS = re.compile(r"^(read\w*|requireKey|parse\w*|isAuto|joinPath)$")


def strip_comments(text):
    text = re.sub(r"/\*.*?\*/", " ", text, flags=re.S)
    out = []
    for line in text.split("\n"):
        # drop // comments outside string literals
        in_str, i, cut = False, 0, len(line)
        while i < len(line):
            c = line[i]
            if c == "\\" and in_str:
                i += 2
                continue
            if c == '"':
                in_str = not in_str
            elif not in_str and line.startswith("//", i):
                cut = i
                break
            i += 1
        out.append(line[:cut])
    return "\n".join(out)


def sources(repo):
    return {p: strip_comments(p.read_text(errors="replace")) for p in sorted((repo / "src").rglob("*.cpp"))}


def function_body(srcs, name):
    """The body of the definition of `name` (a plain or Class::member name)."""
    short = name.split("::")[-1]
    head = re.compile(r"^(?:[A-Za-z_][^;\n]*?[\s*&])?" + re.escape(name) + r"\s*\(", re.M)
    found = []
    for path, text in srcs.items():
        for m in head.finditer(text):
            if "::" not in name and re.search(r"::\s*" + re.escape(short) + r"\s*\($", text[m.start():m.end()]):
                continue
            brace = text.find("{", m.end())
            if brace < 0 or ";" in text[m.end():brace].replace("::", ""):
                continue  # a declaration
            depth, i = 0, brace
            while i < len(text):
                if text[i] == '"':
                    i = text.index('"', i + 1) if text[i + 1] != '"' else i + 1
                    while text[i - 1] == "\\" and text[i - 2] != "\\":
                        i = text.index('"', i + 1)
                elif text[i] == "{":
                    depth += 1
                elif text[i] == "}":
                    depth -= 1
                    if depth == 0:
                        break
                i += 1
            signature = text[m.start():brace]
            found.append((path, signature, text[brace:i + 1]))
    if len(found) != 1:
        where = ", ".join(str(p) for p, _, _ in found) or "nowhere"
        raise LookupError(f"the definition of {name} found {len(found)} times ({where})")
    return found[0]


def yaml_vars(signature, body):
    names = re.findall(r"YAML::Node\s*&?\s*(\w+)", signature + body)
    names += re.findall(r"\bauto\s*&?\s*(\w+)\s*=\s*\w+\[", body)
    return set(names)


def keys_of(signature, body, prefix, file_text=""):
    """Keys read in one function, with `prefix` for its YAML params; `file_text` holds the
    KnownKeys tables that its rejectUnknownKeys calls name."""
    variables = yaml_vars(signature, body)
    prefixes = {v: prefix for v in variables}
    # a node taken from a key of another: `YAML::Node node = root["tf"]`, `= requireKey(root, "k", ...)`
    for var, parent, key in re.findall(
            r"YAML::Node\s*&?\s*(\w+)\s*=\s*(?:(\w+)\s*\[\s*\"([^\"]+)\"\s*\])", body):
        prefixes[var] = prefixes.get(parent, prefix) + key + "/"
    for var, parent, key in re.findall(
            r"YAML::Node\s*&?\s*(\w+)\s*=\s*requireKey\(\s*(\w+)\s*,\s*\"([^\"]+)\"", body):
        prefixes[var] = prefixes.get(parent, prefix) + key + "/"
    keys = set()
    assigned_from = {var for var in prefixes if prefixes[var] != prefix}
    for var, key in re.findall(r"\b(\w+)\s*\[\s*\"([^\"]+)\"\s*\]", body):
        if var in prefixes:
            keys.add(prefixes[var] + key)
    for fn, var, key in re.findall(r"\b([\w:]+)\(\s*(\w+)\s*,\s*\"([^\"]+)\"", body):
        if var in prefixes and (VALUE_READERS.match(fn.split("::")[-1])):
            keys.add(prefixes[var] + key)
    for var, table in re.findall(r"\brejectUnknownKeys\(\s*(\w+)\s*,[^;]*?,\s*(\w+)\s*\)", body):
        m = re.search(r"\bKnownKeys\s+" + re.escape(table) + r"\s*=\s*\{([^}]*)\}", file_text)
        if var in prefixes and m:
            keys.update(prefixes[var] + k for k in re.findall(r"\"([^\"]+)\"", m.group(1)))
    for key in re.findall(r"\bchild\(\s*\"([^\"]+)\"\s*\)", body):  # a lambda over the params
        keys.add(prefix + key)
    for var, lst in re.findall(r"withParamFiles\(\s*[\w()]*?(\w+)\)?\s*,\s*\{([^}]*)\}", body):
        keys.update(prefix + k for k in re.findall(r"\"([^\"]+)\"", lst))
    # for (const char* key : {"plant", "uio"}) ... root[key]
    for m in re.finditer(r"for\s*\([^:;]*:\s*\{([^}]*)\}\s*\)", body):
        if re.search(r"\b\w+\s*\[\s*key\s*\]", body[m.end():]):
            keys.update(prefix + k for k in re.findall(r"\"([^\"]+)\"", m.group(1)))
    # a node read from a key and then read by key is a map of params: keep its children only
    parents = {prefixes[v].rstrip("/") for v in assigned_from}
    return {k for k in keys if not (k in parents and any(o.startswith(k + "/") for o in keys))}


def code_keys(srcs, node):
    spec = READERS[node]
    keys = set()
    for name in spec["scan"]:
        path, signature, body = function_body(srcs, name)
        for prefix in ENTRY_PREFIX.get(name.split("::")[-1], [""]):
            keys |= keys_of(signature, body, prefix, srcs[path])
    keys = {k for k in keys if not any(o.startswith(k + "/") for o in keys)}  # a map: its entries
    # every function the top parser hands its param tree to must be scanned or be a value reader
    _, signature, body = function_body(srcs, spec["top"])
    tree = re.findall(r"YAML::Node\s*(?:&\s*)?(\w+)\s*=\s*withParamFiles", body) + \
        [v for v in re.findall(r"YAML::Node\s*&\s*(\w+)", signature)]
    unscanned = set()
    for var in tree:
        for fn in re.findall(r"\b([\w:]+)\(\s*" + re.escape(var) + r"\b", body):
            base = fn.split("::")[-1]
            if fn in spec["scan"] or base in spec["scan"] or fn in spec["leaf"] or base in spec["leaf"]:
                continue
            if re.match(r"^read(Bool|Double|Int|String|Positive|Vector|Matrix|DoubleList)$", base):
                continue
            unscanned.add(fn)
    return keys, unscanned


def cfg_keys(repo):
    text = (repo / "cfg" / "ResetUIO.cfg").read_text()
    return set(re.findall(r"^gen\.add\(\s*\"(\w+)\"", text, flags=re.M))


def expand(token):
    m = re.fullmatch(r"([^{}]*)\{([^{}]*)\}([^{}]*)", token)
    if not m:
        return [token]
    return [m.group(1) + part.strip() + m.group(3) for part in m.group(2).split(",")]


def doc_tables(page):
    """{node: (set of keys, set of reconfigurable keys, [(key, line)])} from the page."""
    tables, node, header = {}, None, None
    for number, line in enumerate(page.split("\n"), 1):
        m = re.match(r"^## `?(\w+)`?", line)
        if m:
            node = m.group(1) if m.group(1) in READERS else None
            header = None
            continue
        if node is None or not line.startswith("|"):
            continue
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if header is None:
            header = [c.lower() for c in cells]
            continue
        if set(line) <= set("|-: "):
            continue
        names = [k for tok in re.findall(r"`([^`]+)`", cells[0]) for k in expand(tok)]
        if not names:
            raise ValueError(f"line {number}: a row without a param name in backticks")
        keys, reconf, rows = tables.setdefault(node, (set(), set(), []))
        for k in names:
            if k in keys:
                raise ValueError(f"line {number}: `{k}` listed twice")
            keys.add(k)
            rows.append((k, number))
        if "reconfigure" in header and cells[header.index("reconfigure")].lower().startswith("yes"):
            reconf.update(names)
    return tables


def copies(repo, page_path):
    """[(page, line, key)] of the param tables elsewhere in doc/ (a table whose first header
    cell is `param`): context for one topic, each key must still be one the node reads."""
    found = []
    for page in sorted((repo / "doc").rglob("*.md")):
        if page.resolve() == page_path.resolve():
            continue
        in_table = False
        for number, line in enumerate(page.read_text(errors="replace").split("\n"), 1):
            if not line.startswith("|"):
                in_table = False
                continue
            cells = [c.strip() for c in line.strip().strip("|").split("|")]
            if not in_table:
                in_table = cells[0].lower() == "param"
                header_line = number
                continue
            if set(line) <= set("|-: ") or number == header_line:
                continue
            for tok in re.findall(r"`([^`]+)`", cells[0]):
                found += [(page.relative_to(repo), number, k) for k in expand(tok)]
    return found


def main():
    repo = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else pathlib.Path(__file__).resolve().parent.parent)
    page_path = repo / "doc" / "parameters.md"
    try:
        srcs = sources(repo)
        tables = doc_tables(page_path.read_text())
        found = {node: code_keys(srcs, node) for node in READERS}
        cfg = cfg_keys(repo)
    except (OSError, LookupError, ValueError) as err:
        print(f"check_param_doc: {err}")
        return 2
    failures = []
    for node, (keys, unscanned) in found.items():
        if not keys:
            failures.append(f"{node}: no key found in the sources (the scan is broken)")
        for fn in sorted(unscanned):
            failures.append(f"{node}: {fn}() gets the param tree and is not scanned: add it to READERS")
        doc_keys, doc_reconf, _ = tables.get(node, (set(), set(), []))
        if not doc_keys:
            failures.append(f"{node}: no table under '## {node}' in {page_path.name}")
        for k in sorted(keys - doc_keys):
            failures.append(f"{node}: `{k}` is read by the code but missing from {page_path.name}")
        for k in sorted(doc_keys - keys):
            failures.append(f"{node}: `{k}` is in {page_path.name} but no code reads it")
        if node == "reset_uio_node":
            for k in sorted(cfg - doc_reconf):
                failures.append(f"{node}: `{k}` is in cfg/ResetUIO.cfg but not marked reconfigure: yes")
            for k in sorted(doc_reconf - cfg):
                failures.append(f"{node}: `{k}` is marked reconfigure: yes but not in cfg/ResetUIO.cfg")
            for k in sorted(cfg - keys):
                failures.append(f"{node}: `{k}` is in cfg/ResetUIO.cfg but the node does not read it at start-up")
    node_keys = found["reset_uio_node"][0]
    for page, number, k in copies(repo, page_path):
        if k not in node_keys:
            failures.append(f"{page}:{number}: `{k}` is no param of reset_uio_node")
    for line in failures:
        print("check_param_doc: " + line)
    counts = ", ".join(f"{node} {len(k)} keys" for node, (k, _) in found.items())
    print(f"check_param_doc: {counts}, {len(cfg)} reconfigurable; "
          + ("FAILED" if failures else f"{page_path.name} agrees"))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
