#!/usr/bin/env python3
"""Runs one headless-Blender test script the way ctest does (tests/blender/
CMakeLists.txt): a fresh temporary user-scripts folder (BLENDER_USER_SCRIPTS,
where harness.install_addon installs the zip), the given extra environment,
Blender 3.4 in background mode with factory settings, and the script's exit
status passed on (77 = skipped, also when Blender is not installed).

  tests/blender/run.py [--blender PATH] [--env NAME=VALUE]... [--timeout S]
      SCRIPT.py [-- SCRIPT ARGS...]
"""

import argparse
import os
import shutil
import signal
import subprocess
import sys
import tempfile

SKIP = 77


def main():
    argv = sys.argv[1:]
    script_args = []
    if "--" in argv:
        i = argv.index("--")
        argv, script_args = argv[:i], argv[i + 1:]
    ap = argparse.ArgumentParser(prog="run.py")
    ap.add_argument("--blender", default=os.environ.get("BLENDER", "blender"))
    ap.add_argument("--env", action="append", default=[], metavar="NAME=VALUE")
    ap.add_argument("--timeout", type=float, default=600)
    ap.add_argument("script")
    args = ap.parse_args(argv)

    blender = shutil.which(args.blender)
    if blender is None:
        print(f"run.py: SKIP: Blender ({args.blender}) is not installed", flush=True)
        return SKIP
    env = dict(os.environ)
    # Repeatable runs: no user configuration, fixed locale and hash seed.
    env.update(LC_ALL="C", TZ="UTC", PYTHONHASHSEED="0")
    for item in args.env:
        name, sep, value = item.partition("=")
        if not sep:
            print(f"run.py: --env wants NAME=VALUE, got {item!r}", file=sys.stderr)
            return 2
        env[name] = value
    with tempfile.TemporaryDirectory(prefix="lucent-blender-") as tmp:
        env["BLENDER_USER_SCRIPTS"] = os.path.join(tmp, "scripts")
        env["BLENDER_USER_CONFIG"] = os.path.join(tmp, "config")
        env["TMPDIR"] = tmp
        os.makedirs(env["BLENDER_USER_SCRIPTS"])
        cmd = [blender, "-b", "--factory-startup", "--python-exit-code", "1",
               "--python", os.path.abspath(args.script), "--"] + script_args
        print("run.py:", " ".join(cmd), flush=True)
        try:
            proc = subprocess.run(cmd, env=env, timeout=args.timeout)
        except subprocess.TimeoutExpired:
            print(f"run.py: FAIL: Blender ran past {args.timeout:.0f} s", flush=True)
            return 1
    if proc.returncode < 0:
        name = signal.Signals(-proc.returncode).name
        print(f"run.py: FAIL: Blender died of {name}", flush=True)
        return 1
    return proc.returncode


if __name__ == "__main__":
    sys.exit(main())
