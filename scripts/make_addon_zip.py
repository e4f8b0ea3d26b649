#!/usr/bin/env python3
"""Packs the Blender addon: build/lucent-blender.zip = lucent/*.py + lucent/liblucent.so.0
(+ lucent/liblucent_oiio.so, the OpenImageIO plugin for texture files other than PNG).

  scripts/make_addon_zip.py --source blender_addon/lucent \
      --library build/lib/liblucent.so.0 --plugin build/lib/liblucent_oiio.so \
      --out build/lucent-blender.zip

The library's symlink chain is resolved and stored as a plain file named
liblucent.so.0 (what capi.load looks for next to __init__.py); the plugin goes
next to it, where liblucent looks for it on first use. Entries are written in
sorted order with a fixed timestamp, so the zip is repeatable.
"""

import argparse
import os
import sys
import zipfile

FIXED_TIME = (2020, 1, 1, 0, 0, 0)


def add(zf, arcname, path, mode):
    info = zipfile.ZipInfo(arcname, FIXED_TIME)
    info.compress_type = zipfile.ZIP_DEFLATED
    info.external_attr = (0o100000 | mode) << 16
    with open(path, "rb") as f:
        zf.writestr(info, f.read())


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--source", required=True, help="the addon package folder (blender_addon/lucent)")
    ap.add_argument("--library", required=True, help="liblucent.so.0 to bundle")
    ap.add_argument("--plugin", help="liblucent_oiio.so to bundle next to the library")
    ap.add_argument("--out", required=True, help="the zip to write")
    args = ap.parse_args()
    if not os.path.isfile(os.path.join(args.source, "__init__.py")):
        print("make_addon_zip: %s has no __init__.py" % args.source, file=sys.stderr)
        return 1
    lib = os.path.realpath(args.library)
    if not os.path.isfile(lib):
        print("make_addon_zip: library %s not found" % args.library, file=sys.stderr)
        return 1
    plugin = os.path.realpath(args.plugin) if args.plugin else None
    if plugin and not os.path.isfile(plugin):
        print("make_addon_zip: plugin %s not found" % args.plugin, file=sys.stderr)
        return 1
    sources = sorted(n for n in os.listdir(args.source) if n.endswith(".py"))
    tmp = args.out + ".tmp"
    with zipfile.ZipFile(tmp, "w") as zf:
        for name in sources:
            add(zf, "lucent/" + name, os.path.join(args.source, name), 0o644)
        add(zf, "lucent/liblucent.so.0", lib, 0o755)
        if plugin:
            add(zf, "lucent/liblucent_oiio.so", plugin, 0o755)
    os.replace(tmp, args.out)
    extra = " + liblucent_oiio.so" if plugin else ""
    print("make_addon_zip: wrote %s (%d modules + liblucent.so.0%s)" % (args.out, len(sources), extra))
    return 0


if __name__ == "__main__":
    sys.exit(main())
