#!/usr/bin/env python3
"""Builds the fuzzers' seed corpora at run time from the repository's own
files (nothing generated is committed): make_corpus.py OUT writes
OUT/fuzz_sdl (reference/scenes/*.pov, reference/pov/scenes/*.pov,
reference/pov/blender/*.pov and the SDL raw strings R"(...)" in tests/pov/*.cpp),
OUT/fuzz_gltf (every .gltf/.glb in reference/ and tests/) and OUT/fuzz_capi
(empty: its seeds are the hand-made tests/fuzz/seeds/fuzz_capi). Each file is
named by a hash of its content, so running it again changes nothing."""
import glob
import hashlib
import os
import re
import sys

root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def put(folder, data):
    os.makedirs(folder, exist_ok=True)
    name = hashlib.sha1(data).hexdigest()[:16]
    with open(os.path.join(folder, name), "wb") as f:
        f.write(data)


def files(*patterns):
    out = []
    for p in patterns:
        out += glob.glob(os.path.join(root, p), recursive=True)
    return sorted(f for f in out if "/build" not in os.path.relpath(f, root))


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: make_corpus.py OUT")
    out = sys.argv[1]
    counts = {}
    sdl = os.path.join(out, "fuzz_sdl")
    for f in files("reference/scenes/*.pov", "reference/pov/scenes/*.pov", "reference/pov/blender/*.pov"):
        put(sdl, open(f, "rb").read())
    raw = re.compile(r'R"([^(\s]{0,16})\((.*?)\)\1"', re.S)
    for f in files("tests/pov/*.cpp"):
        for m in raw.finditer(open(f, encoding="utf-8").read()):
            if "{" in m.group(2) or "#" in m.group(2):
                put(sdl, m.group(2).encode())
    gltf = os.path.join(out, "fuzz_gltf")
    for f in files("reference/**/*.glb", "reference/**/*.gltf", "tests/**/*.glb", "tests/**/*.gltf"):
        put(gltf, open(f, "rb").read())
    os.makedirs(os.path.join(out, "fuzz_capi"), exist_ok=True)
    for t in ("fuzz_sdl", "fuzz_gltf", "fuzz_capi"):
        counts[t] = len(os.listdir(os.path.join(out, t)))
    print("seed corpora in %s: %s" % (out, ", ".join("%s %d" % kv for kv in counts.items())))


main()
