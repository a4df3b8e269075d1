#!/usr/bin/env python3
"""Checks zipit's module layering from the #include lines of include/zipit and src:

  * every file belongs to one module (its folder) and includes only its own module and the
    modules its CMake target links (DEPENDS, transitively, as read from CMakeLists.txt);
  * the header graph has no cycle.

  check_includes.py SOURCE_DIR        exit 0 when clean, 1 with one line per finding"""
import re, sys
from pathlib import Path

root = Path(sys.argv[1]).resolve()
include_re = re.compile(r'^\s*#\s*include\s+[<"](zipit/[^">]+)[">]', re.M)


def module_deps():
    """module -> modules it links directly, from zipit_module(NAME DEPENDS zipit::X ... SOURCES)."""
    text = (root / "CMakeLists.txt").read_text()
    deps = {}
    for m in re.finditer(r"zipit_module\((\w+)\s+DEPENDS\s+(.*?)\s+SOURCES", text, re.S):
        deps[m.group(1)] = [d.split("::")[1] for d in m.group(2).split() if d.startswith("zipit::")]
    return deps


def closure(deps):
    full = {}
    def visit(m, seen=()):
        if m in seen:
            raise SystemExit(f"check_includes: CMake module cycle through {m}")
        if m not in full:
            out = set()
            for d in deps.get(m, []):
                out |= {d} | visit(d, seen + (m,))
            full[m] = out
        return full[m]
    for m in deps:
        visit(m)
    return full


def module_of(path):
    rel = path.relative_to(root)
    parts = rel.parts
    if parts[0] == "include" and len(parts) > 3:
        return parts[2]
    if parts[0] == "src" and len(parts) > 2:
        return parts[1]
    return None  # include/zipit/zipit.hpp, the umbrella


deps = module_deps()
allowed = closure(deps)
allowed["pipeline"] = set(deps)            # the zipit target links every module
allowed["cli"] = set(deps) | {"pipeline"}  # the program on top
findings = []
graph = {}
files = list((root / "include/zipit").rglob("*.hpp")) + list((root / "src").rglob("*.[ch]pp"))
for f in files:
    mod = module_of(f)
    includes = include_re.findall(f.read_text())
    key = str(f.relative_to(root))
    graph[key] = ["include/" + i for i in includes]
    if mod is None:
        continue
    if mod not in allowed:
        findings.append(f"{key}: folder '{mod}' is not a module of CMakeLists.txt")
        continue
    for inc in includes:
        parts = inc.split("/")
        target = parts[1] if len(parts) > 2 else None
        if target is None:
            if inc != "zipit/zipit.hpp":
                findings.append(f"{key}: includes {inc}, which is in no module")
            elif mod != "cli":
                findings.append(f"{key}: includes the umbrella zipit.hpp; include the headers it needs")
            continue
        if target != mod and target not in allowed[mod]:
            findings.append(f"{key}: module '{mod}' includes {inc} from '{target}', which it does not link")

# Cycles among headers (depth-first search with colours).
state = {}
def dfs(node, stack):
    state[node] = 1
    for nxt in graph.get(node, []):
        if state.get(nxt) == 1:
            findings.append("include cycle: " + " -> ".join(stack[stack.index(nxt):] + [nxt]) if nxt in stack
                            else f"include cycle through {nxt}")
        elif state.get(nxt) is None and nxt in graph:
            dfs(nxt, stack + [nxt])
    state[node] = 2
for node in graph:
    if state.get(node) is None:
        dfs(node, [node])

for line in findings:
    print("check_includes: " + line)
print(f"check_includes: {len(files)} files, {sum(len(v) for v in graph.values())} zipit includes, "
      f"{len(findings)} findings")
sys.exit(1 if findings else 0)
