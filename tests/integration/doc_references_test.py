#!/usr/bin/env python3
"""Every reference a reader follows resolves, named by file and line when it does not:

- each relative link of the README, CHANGELOG.md and docs/*.md leads to a file or folder of the
  repository, and a #fragment to a heading of the Markdown file it names (GitHub's anchors);
- no link leaves the repository (an address with a scheme is a dead end in a vehicle's clone);
- each `module/file.h` (or .cc) named in the README, the guides or a comment of lib/, services/,
  tools/, tests/, fuzz/, proto/ or idl/ is a file of lib/ (or of the build's generated headers: roadcast_dds/,
  *.pb.h); CHANGELOG.md may name files that are gone.

    doc_references_test.py SOURCE_DIR
"""
import pathlib
import re
import sys

root = pathlib.Path(sys.argv[1]).resolve()
failures = []

LINK = re.compile(r"(?<!!)\[[^\]]*\]\(([^)\s]+)\)")
SCHEME = re.compile(r"^[a-z][a-z0-9+.-]*:", re.I)
# A lib/ header or source named as module/file.ext or lib/module/file.ext: lower-case module, then
# a file name.
LIB_FILE = re.compile(r"(?<![\w/.-])(?:lib/)?([a-z][a-z0-9_]*)/([a-z0-9_]+\.(?:h|cc))\b")
GENERATED = ("roadcast_dds", "autoware_dds")


def anchors(markdown):
    """GitHub's heading anchors: lower case, punctuation dropped, spaces to hyphens, repeats numbered."""
    seen = {}
    out = set()
    in_code = False
    for line in markdown.splitlines():
        if line.startswith("```"):
            in_code = not in_code
            continue
        m = re.match(r"^#{1,6}\s+(.*?)\s*#*\s*$", line)
        if in_code or not m:
            continue
        text = re.sub(r"`|\*|_(?=\W|$)|(?<=\W)_", "", m.group(1))
        slug = re.sub(r"[^\w\- ]", "", text.lower()).replace(" ", "-")
        n = seen.get(slug, 0)
        seen[slug] = n + 1
        out.add(slug if n == 0 else f"{slug}-{n}")
    return out


def lib_file_exists(module, name):
    if module in GENERATED or name.endswith(".pb.h"):
        return True
    return (root / "lib" / module / name).is_file()


def check_lib_names(path, lineno, text):
    for module, name in LIB_FILE.findall(text):
        if not (root / "lib" / module).is_dir() and module not in GENERATED:
            continue  # not a lib/ module: a path of another kind (tests/unit, deploy/dds, ...)
        if not lib_file_exists(module, name):
            failures.append(f"{path.relative_to(root)}:{lineno}: names {module}/{name}, which lib/{module}/ does not hold")


docs = [root / "README.md", root / "CHANGELOG.md"] + sorted((root / "docs").glob("*.md"))
anchor_cache = {}
for doc in docs:
    in_code = False
    for lineno, line in enumerate(doc.read_text(encoding="utf-8").splitlines(), 1):
        if line.startswith("```"):
            in_code = not in_code
        if doc.name != "CHANGELOG.md":
            check_lib_names(doc, lineno, line)
        if in_code:
            continue
        for target in LINK.findall(line):
            where = f"{doc.relative_to(root)}:{lineno}"
            if SCHEME.match(target):
                failures.append(f"{where}: {target} points outside the repository")
                continue
            file_part, _, fragment = target.partition("#")
            dest = (doc.parent / file_part).resolve() if file_part else doc
            if root not in dest.parents and dest != root:
                failures.append(f"{where}: {target} leaves the repository")
                continue
            if not dest.exists():
                failures.append(f"{where}: {target}: no such file")
                continue
            if fragment and dest.suffix == ".md":
                if dest not in anchor_cache:
                    anchor_cache[dest] = anchors(dest.read_text(encoding="utf-8"))
                if fragment not in anchor_cache[dest]:
                    failures.append(f"{where}: {target}: {dest.relative_to(root)} has no heading #{fragment}")

COMMENT = re.compile(r"//(.*)$|^\s*#\s(.*)$")
for folder in ("lib", "services", "tools", "tests", "fuzz", "proto", "idl"):
    for source in sorted((root / folder).rglob("*")):
        if source.suffix not in (".h", ".cc", ".proto", ".sh", ".py", ".cmake") or "node_modules" in source.parts:
            continue
        if source.resolve() == pathlib.Path(__file__).resolve():
            continue
        for lineno, line in enumerate(source.read_text(encoding="utf-8", errors="replace").splitlines(), 1):
            m = COMMENT.search(line)
            if m:
                check_lib_names(source, lineno, m.group(1) or m.group(2) or "")

for f in failures:
    print(f)
print(f"{len(failures)} references do not resolve" if failures else "every reference resolves")
sys.exit(1 if failures else 0)
