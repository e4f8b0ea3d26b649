#!/usr/bin/python3
"""ctest blender.addon_imports: the addon's modules (blender_addon/lucent/*.py)
import each other without a cycle. Every relative import counts, at module
level or inside a function (a function-level import is how a cycle hides:
engine.py and viewport.py imported each other that way before issue 16).
Needs no Blender: the sources are parsed, not imported.

  check_addon_imports.py blender_addon/lucent
"""

import ast
import os
import sys


def edges(package):
    """{module: {modules it imports from the package}} (the package itself is '__init__')."""
    names = {f[:-3] for f in os.listdir(package) if f.endswith(".py")}
    graph = {}
    for name in sorted(names):
        tree = ast.parse(open(os.path.join(package, name + ".py")).read(), name + ".py")
        out = set()
        for node in ast.walk(tree):
            if isinstance(node, ast.ImportFrom) and node.level == 1:
                if node.module:  # from .x import y
                    out.add(node.module.split(".")[0])
                else:  # from . import x, y
                    out.update(a.name for a in node.names if a.name in names)
        graph[name] = out & names
    return graph


def find_cycle(graph):
    """A list of modules forming a cycle, or None."""
    state = {}
    stack = []

    def visit(n):
        state[n] = "open"
        stack.append(n)
        for m in sorted(graph[n]):
            if state.get(m) == "open":
                return stack[stack.index(m):] + [m]
            if m not in state:
                found = visit(m)
                if found:
                    return found
        stack.pop()
        state[n] = "done"
        return None

    for n in sorted(graph):
        if n not in state:
            found = visit(n)
            if found:
                return found
    return None


def main():
    package = sys.argv[1] if len(sys.argv) > 1 else os.path.join(
        os.path.dirname(os.path.abspath(__file__)), "..", "..", "blender_addon", "lucent")
    graph = edges(package)
    for name, deps in sorted(graph.items()):
        print("%s -> %s" % (name, ", ".join(sorted(deps)) or "-"))
    if "engine" not in graph or "viewport" not in graph["engine"]:
        print("FAIL: expected engine to import viewport (is this the addon?)")
        return 1
    cycle = find_cycle(graph)
    if cycle:
        print("FAIL: import cycle: %s" % " -> ".join(cycle))
        return 1
    print("PASS: %d modules, no import cycle" % len(graph))
    return 0


if __name__ == "__main__":
    sys.exit(main())
