#!/usr/bin/env python3
# Runs the hostile-input corpus through the `lucent` command line: every input
# of MANIFEST.json (optionally only the categories starting with --prefix) is
# rendered at 16x12 under a wall-time bound and a peak-RSS bound, and must end
# with exit status 1 and a clear message: no signal, no success (unless the
# manifest says `"expect": "render"`), stderr naming the file (and, for SDL,
# `:LINE:COL:`), with text after the location, and none of the words of a
# crash or a sanitizer report. `--check-manifest` also checks that every file
# under the format folders is listed and every listed file exists.
import argparse
import concurrent.futures
import json
import os
import re
import resource
import signal
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
FORMATS = ["sdl", "gltf", "glb", "textures", "ini"]
CRASH_WORDS = ["terminate called", "Segmentation", "AddressSanitizer", "LeakSanitizer",
               "runtime error", "Aborted", "core dumped", "std::bad_alloc", "what():",
               "basic_string", "vector::_M", "stack overflow", "Assertion"]


def load_manifest():
    with open(os.path.join(HERE, "MANIFEST.json")) as f:
        return json.load(f)["files"]


def check_manifest(files):
    """Problems with the manifest: unlisted files, missing files, bad fields."""
    problems = []
    listed = {e["path"] for e in files}
    for fmt in FORMATS:
        for dirpath, _, names in os.walk(os.path.join(HERE, fmt)):
            for n in names:
                rel = os.path.relpath(os.path.join(dirpath, n), HERE)
                if rel not in listed:
                    problems.append("%s: not in MANIFEST.json" % rel)
    for e in files:
        if not os.path.isfile(os.path.join(HERE, e["path"])):
            problems.append("%s: listed but missing" % e["path"])
        if os.path.dirname(e["path"]) != e["category"]:
            problems.append("%s: category %s is not its folder" % (e["path"], e["category"]))
        if not e.get("description"):
            problems.append("%s: no description" % e["path"])
        if e.get("expect", "error") not in ("error", "render"):
            problems.append("%s: expect must be error or render" % e["path"])
        if e.get("expect") == "render" and not e.get("why"):
            problems.append("%s: expect render without a why" % e["path"])
    return problems


def under_sanitizer(binary):
    if os.environ.get("LUCENT_SANITIZER"):
        return True
    try:
        with open(binary, "rb") as f:
            data = f.read()
        return b"__asan_init" in data or b"__tsan_init" in data or b"__msan_init" in data
    except OSError:
        return False


def command_for(entry, lucent, out):
    path = os.path.join(HERE, entry["path"])
    if entry.get("cli") == "pov":
        # POV-Ray's form: the INI file and switches.
        return [lucent, path, "+W16", "+H12", "+O" + out, "--quiet"]
    return [lucent, "render", path, "-o", out, "--width", "16", "--height", "12", "--quiet",
            "--threads", "1"] + entry.get("args", [])


def run_one(entry, lucent, tmp, timeout, max_rss_kib, limit_as):
    out = os.path.join(tmp, entry["path"].replace("/", "_") + ".png")
    errpath = out + ".stderr"
    cmd = command_for(entry, lucent, out)

    def preexec():
        if limit_as:
            resource.setrlimit(resource.RLIMIT_AS, (limit_as, limit_as))
        resource.setrlimit(resource.RLIMIT_CORE, (0, 0))

    start = time.monotonic()
    with open(errpath, "wb") as err:
        proc = subprocess.Popen(cmd, cwd=ROOT, stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL,
                                stderr=err, preexec_fn=preexec)
        timed_out = False
        while True:
            pid, status, usage = os.wait4(proc.pid, os.WNOHANG)
            if pid:
                break
            if time.monotonic() - start > timeout:
                timed_out = True
                proc.kill()
                pid, status, usage = os.wait4(proc.pid, 0)
                break
            time.sleep(0.005)
        proc.returncode = 0  # reaped here; keep Popen from waiting again
    elapsed = time.monotonic() - start
    with open(errpath, "rb") as f:
        stderr = f.read().decode("utf-8", "replace")
    rss_kib = usage.ru_maxrss
    problems = []
    if timed_out:
        problems.append("ran past %.0f s" % timeout)
    elif os.WIFSIGNALED(status):
        problems.append("killed by signal %d (%s)" % (os.WTERMSIG(status),
                                                     signal.Signals(os.WTERMSIG(status)).name))
    else:
        code = os.WEXITSTATUS(status)
        want = 0 if entry.get("expect") == "render" else 1
        if code != want:
            problems.append("exit status %d, expected %d" % (code, want))
    if rss_kib > max_rss_kib:
        problems.append("peak RSS %d MiB over %d MiB" % (rss_kib // 1024, max_rss_kib // 1024))
    for w in CRASH_WORDS:
        if w in stderr:
            problems.append("stderr has '%s'" % w)
    if entry.get("expect") != "render" and not timed_out:
        problems += message_problems(entry, stderr)
    return entry, problems, elapsed, rss_kib, stderr


def message_problems(entry, stderr):
    """What is unclear about the error message in `stderr`."""
    problems = []
    names = [entry.get("names") or os.path.basename(entry["path"])]
    if entry.get("names"):
        names.append(os.path.basename(entry["path"]))
    lines = [l for l in stderr.splitlines() if "error" in l.lower()]
    hit = [l for l in lines if any(n in l for n in names)]
    if not hit:
        problems.append("no error line names %s" % " or ".join(names))
        return problems
    line = hit[0]
    is_sdl = entry["path"].endswith((".pov", ".inc")) or (entry.get("names") or "").endswith(".inc")
    if entry["path"].startswith("sdl/") and is_sdl:
        m = re.search(r":(\d+):(\d+):", line)
        if not m:
            problems.append("SDL error without :LINE:COL: '%s'" % line[:160])
    if entry.get("cli") == "pov" and entry["path"].endswith(".ini") and "ini" in line:
        pass
    # Text after the last location or "error:" marker must say something.
    tail = re.split(r"error:|: ", line)[-1].strip()
    if len(tail) < 8:
        problems.append("error message says nothing after the location: '%s'" % line[:160])
    if entry.get("message") and entry["message"] not in stderr:
        problems.append("stderr lacks '%s'" % entry["message"])
    return problems


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--lucent", required=True)
    ap.add_argument("--prefix", action="append", default=[],
                    help="only categories starting with this (repeatable)")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--timeout", type=float, default=10.0)
    ap.add_argument("--max-rss-mib", type=int, default=1024)
    ap.add_argument("--check-manifest", action="store_true")
    ap.add_argument("--verbose", action="store_true")
    args = ap.parse_args()
    files = load_manifest()
    failures = 0
    if args.check_manifest:
        problems = check_manifest(files)
        for p in problems:
            print("MANIFEST: " + p)
        failures += len(problems)
        print("%d files listed, %d problems" % (len(files), len(problems)))
        if not args.prefix:
            return 1 if failures else 0
    todo = [e for e in files if not e.get("support")
            and (not args.prefix or any(e["category"].startswith(p) for p in args.prefix))]
    if not todo:
        print("no inputs match %s" % args.prefix)
        return 1
    lucent = os.path.abspath(args.lucent)
    limit_as = 0 if under_sanitizer(lucent) else 8 << 30
    max_rss = args.max_rss_mib * 1024
    slowest = (0.0, "")
    biggest = (0, "")
    with tempfile.TemporaryDirectory(prefix="lucent-hostile-") as tmp:
        with concurrent.futures.ThreadPoolExecutor(args.jobs) as pool:
            futures = [pool.submit(run_one, e, lucent, tmp, args.timeout, max_rss, limit_as)
                       for e in todo]
            for fut in concurrent.futures.as_completed(futures):
                entry, problems, elapsed, rss, stderr = fut.result()
                slowest = max(slowest, (elapsed, entry["path"]))
                biggest = max(biggest, (rss, entry["path"]))
                first = next((l for l in stderr.splitlines() if l.strip()), "")
                if problems:
                    failures += 1
                    print("FAIL %s (%.2f s, %d MiB): %s\n     stderr: %s" % (
                        entry["path"], elapsed, rss // 1024, "; ".join(problems), first[:300]))
                elif args.verbose:
                    print("ok   %s (%.2f s, %d MiB): %s" % (entry["path"], elapsed, rss // 1024,
                                                            first[:200]))
    print("%d inputs, %d failed; slowest %.2f s (%s), largest peak RSS %d MiB (%s)%s" % (
        len(todo), failures, slowest[0], slowest[1], biggest[0] // 1024, biggest[1],
        "" if limit_as else "; RLIMIT_AS not set (sanitizer build)"))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
