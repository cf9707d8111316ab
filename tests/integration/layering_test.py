#!/usr/bin/env python3
"""lib/'s layers as lib/CMakeLists.txt declares them, each breach named by file and line:

- lib/CMakeLists.txt defines the modules bottom up (roadcast_module, or roadcast_module_part for a
  module built as several libraries); every folder of lib/ is a module, and each .cc of a module
  built in parts is in exactly one part;
- a file includes only modules defined before its own, and only what its library links, directly
  or through the libraries it links (for a part of a module: that part, or a part it links); a
  header with no .cc of its stem answers to the union of its module's links;
- the types fastddsgen makes (roadcast_dds/) only where roadcast_idl is linked, and Fast DDS itself
  (fastdds/, fastrtps/, fastcdr/) only in lib/dds, the transport;
- the README's layout lists lib/'s folders in the same order.

    layering_test.py SOURCE_DIR
"""
import pathlib
import re
import sys

root = pathlib.Path(sys.argv[1]).resolve()
lib = root / "lib"
failures = []
FAST_DDS = re.compile(r'^#include [<"](fastdds|fastrtps|fastcdr)/')
INCLUDE = re.compile(r'^#include "([^"]+)"')


def calls(text):
    """(function, [arguments]) of each roadcast_module and roadcast_module_part call, in order."""
    text = "\n".join(line.split("#", 1)[0] for line in text.splitlines())
    for m in re.finditer(r"^(roadcast_module|roadcast_module_part)\(([^)]*)\)", text, re.M):
        yield m.group(1), m.group(2).split()


class Library:
    def __init__(self, module, part, sources, links):
        self.module, self.part, self.sources, self.links = module, part, sources, links


libraries = {}  # target -> Library
order = []  # modules, bottom up
for function, args in calls((lib / "CMakeLists.txt").read_text()):
    module = args[0]
    if function == "roadcast_module":
        target, part = f"roadcast_{module}", None
        sources = sorted(p.name for p in (lib / module).glob("*.cc"))
        links = args[1:]
    else:
        part = args[1]
        target = f"roadcast_{module}_{part}"
        keyword, sources, links = None, [], []
        for a in args[2:]:
            if a in ("SOURCES", "LINKS"):
                keyword = a
            elif keyword == "SOURCES":
                sources.append(a)
            elif keyword == "LINKS":
                links.append(a)
    libraries[target] = Library(module, part, sources, links)
    if module not in order:
        order.append(module)
if len(order) < 10:
    sys.exit(f"cannot read the modules of {lib / 'CMakeLists.txt'}")
rank = {m: i for i, m in enumerate(order)}


def reach(target):
    """Every target `target` links, directly or through another, itself included."""
    seen, todo = set(), [target]
    while todo:
        t = todo.pop()
        if t in seen:
            continue
        seen.add(t)
        if t in libraries:
            todo.extend(libraries[t].links)
    return seen


for folder in sorted(p for p in lib.iterdir() if p.is_dir()):
    if folder.name not in rank:
        failures.append(f"lib/{folder.name}/ is no module of lib/CMakeLists.txt")

# Each file of lib/ with the libraries it answers to: its part's, or every part of its module.
part_of = {}  # (module, stem) -> target
for target, library in libraries.items():
    for source in library.sources:
        key = (library.module, pathlib.Path(source).stem)
        if not (lib / library.module / source).exists():
            failures.append(f"lib/CMakeLists.txt: {target} names {library.module}/{source}, which does not exist")
        elif key in part_of:
            failures.append(f"lib/{library.module}/{source} is in both {part_of[key]} and {target}")
        else:
            part_of[key] = target
for module in order:
    for source in sorted((lib / module).glob("*.cc")):
        if (module, source.stem) not in part_of:
            failures.append(f"lib/{module}/{source.name} is in no library of lib/CMakeLists.txt: it is built nowhere")

for module in order:
    targets = [t for t, l in libraries.items() if l.module == module]
    for file in sorted((lib / module).glob("*.[hc]*")):
        if file.suffix not in (".h", ".cc"):
            continue
        own = part_of.get((module, file.stem))
        answers_to = [own] if own else targets
        reachable = set().union(*(reach(t) for t in answers_to))
        reachable_modules = {libraries[t].module for t in reachable if t in libraries}
        relative = file.relative_to(root)
        for number, line in enumerate(file.read_text().splitlines(), 1):
            where = f"{relative}:{number}"
            if FAST_DDS.match(line) and module != "dds":
                failures.append(f"{where}: only lib/dds includes Fast DDS: {line}")
            m = INCLUDE.match(line)
            if not m:
                continue
            include = m.group(1)
            used = include.split("/", 1)[0]
            if used == "roadcast_dds":
                if "roadcast_idl" not in reachable:
                    failures.append(f"{where}: includes {include}, a type fastddsgen makes, but links no roadcast_idl")
                continue
            if used not in rank or "/" not in include:
                continue
            if used != module and rank[used] > rank[module]:
                failures.append(f"{where}: {module} includes {include}, of {used}, which lib/CMakeLists.txt defines after it")
            elif used != module and used not in reachable_modules:
                failures.append(f"{where}: includes {include}, but {' '.join(answers_to)} links nothing of lib/{used}")
            elif used == module and own:
                theirs = part_of.get((module, pathlib.Path(include).stem))
                if theirs and theirs not in reachable:
                    failures.append(f"{where}: includes {include}, of {theirs}, which {own} does not link")

readme = (root / "README.md").read_text()
layout = re.search(r"^## Layout\n(.*?)(?=^## |\Z)", readme, re.M | re.S)
listed = re.findall(r"^lib/([a-z_]+)/ ", layout.group(1) if layout else "", re.M)
if listed != order:
    failures.append(f"README.md's layout lists lib/ as ({' '.join(listed)}), lib/CMakeLists.txt defines ({' '.join(order)})")

for f in failures:
    print(f)
if failures:
    print(f"{len(failures)} breaches of lib/'s layers")
    sys.exit(1)
print(f"lib/'s {len(order)} modules ({len(libraries)} libraries), each including only what it links, below it: {' '.join(order)}")
