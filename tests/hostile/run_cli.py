#!/usr/bin/env python3
# Runs the hostile-input corpus through the `lucent` command line: every input
# of MANIFEST.json (optionally only the categories starting with --prefix) is
# rendered at 16x12 under a CPU-time bound (10 s, or the entry's "cpu_limit";
# CPU time, so that a loaded machine does not fail it; watched while it runs),
# a wall-time kill (240 s, for a child that hangs without using CPU) and a
# peak-RSS bound (1 GiB, from wait4's rusage), with a memory budget below it
# (--max-memory 768M, so the budget must stop what would take GiBs), and must end
# with exit status 1 and a clear message: no signal, no success (unless the
# manifest says `"expect": "render"`), stderr naming the file (and, for SDL,
# `:LINE:COL:`), with text after the location, and none of the words of a
# crash or a sanitizer report. Under a sanitizer build the inputs marked
# "slow" (they run to a limit for seconds) are left out, as counted in the
# summary line, and the CPU bounds are 3x. `--check-manifest` also checks that every file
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
# Below the 1 GiB RSS bound, as test_hostile_capi.cpp's kMemoryBudget.
MEMORY_BUDGET = "768M"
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
        if "slow" in e and not e["slow"]:
            problems.append("%s: slow needs its reason" % e["path"])
        if "cpu_limit" in e and not e.get("cpu_why"):
            problems.append("%s: cpu_limit without a cpu_why" % e["path"])
        if e.get("expect") == "render" and not e.get("why"):
            problems.append("%s: expect render without a why" % e["path"])
    return problems


def usage_now(pid):
    """A running child's resident KiB and CPU seconds, from /proc."""
    rss, cpu = 0, 0.0
    try:
        with open("/proc/%d/status" % pid) as f:
            for line in f:
                if line.startswith("VmRSS:"):
                    rss = int(line.split()[1])
        with open("/proc/%d/stat" % pid) as f:
            fields = f.read().rsplit(")", 1)[1].split()
        cpu = (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")
    except (OSError, IndexError, ValueError):
        pass
    return rss, cpu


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
        # POV-Ray's form: the size first, so that the INI file's own settings win.
        return [lucent, "+W16", "+H12", path, "+O" + out, "--quiet"]
    return [lucent, "render", path, "-o", out, "--width", "16", "--height", "12", "--quiet",
            "--threads", "1", "--max-memory", MEMORY_BUDGET] + entry.get("args", [])


def cpu_scale(sanitized):
    """LUCENT_HOSTILE_CPU_SCALE, else 3 under a sanitizer (ASan runs 2-3x slower), else 1."""
    env = os.environ.get("LUCENT_HOSTILE_CPU_SCALE")
    return float(env) if env else (3.0 if sanitized else 1.0)


def run_one(entry, lucent, tmp, timeout, cpu_limit, max_rss_kib, limit_as, scale=1.0):
    out = os.path.join(tmp, entry["path"].replace("/", "_") + ".png")
    errpath = out + ".stderr"
    cmd = command_for(entry, lucent, out)

    def preexec():
        if limit_as:
            resource.setrlimit(resource.RLIMIT_AS, (limit_as, limit_as))
        resource.setrlimit(resource.RLIMIT_CORE, (0, 0))

    start = time.monotonic()
    with open(errpath, "wb") as err:
        # INI files name their scene relative to the working folder, as povray does.
        cwd = os.path.dirname(os.path.join(HERE, entry["path"])) if entry.get("cli") == "pov" else ROOT
        proc = subprocess.Popen(cmd, cwd=cwd, stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL,
                                stderr=err, preexec_fn=preexec)
        timed_out = over_rss = over_cpu = False
        cpu_bound = entry.get("cpu_limit", cpu_limit) * scale
        wall = max(timeout, 3 * cpu_bound)
        polls = 0
        while True:
            pid, status, usage = os.wait4(proc.pid, os.WNOHANG)
            if pid:
                break
            polls += 1
            if polls % 20 == 0:
                rss, used = usage_now(proc.pid)
                over_rss = rss > max_rss_kib  # stop it now rather than let it take the machine
                over_cpu = used > cpu_bound + 1.0
            if time.monotonic() - start > wall:
                timed_out = True
            if timed_out or over_rss or over_cpu:
                proc.kill()
                pid, status, usage = os.wait4(proc.pid, 0)
                break
            time.sleep(0.005)
        proc.returncode = 0  # reaped here; keep Popen from waiting again
    elapsed = time.monotonic() - start
    with open(errpath, "rb") as f:
        stderr = f.read().decode("utf-8", "replace")
    rss_kib = usage.ru_maxrss
    cpu = usage.ru_utime + usage.ru_stime
    problems = []
    if over_rss:
        problems.append("killed at %d MiB resident, over %d MiB (%.1f s CPU)" % (
            max(rss_kib, max_rss_kib) // 1024, max_rss_kib // 1024, cpu))
    elif over_cpu:
        problems.append("killed after %.1f s of CPU, over %.0f s" % (cpu, cpu_bound))
    elif timed_out:
        problems.append("ran past %.0f s wall (%.1f s CPU)" % (wall, cpu))
    elif cpu > cpu_bound:
        problems.append("used %.1f s CPU, over %.0f s" % (cpu, cpu_bound))
    elif os.WIFSIGNALED(status):
        problems.append("killed by signal %d (%s)" % (os.WTERMSIG(status),
                                                     signal.Signals(os.WTERMSIG(status)).name))
    else:
        code = os.WEXITSTATUS(status)
        want = 0 if entry.get("expect") == "render" else entry.get("exit", 1)
        if code != want:
            problems.append("exit status %d, expected %d" % (code, want))
    if rss_kib > max_rss_kib and not over_rss:
        problems.append("peak RSS %d MiB over %d MiB" % (rss_kib // 1024, max_rss_kib // 1024))
    for w in CRASH_WORDS:
        if w in stderr:
            problems.append("stderr has '%s'" % w)
    if entry.get("expect") != "render" and not (timed_out or over_rss or over_cpu):
        problems += message_problems(entry, stderr)
    return entry, problems, cpu, rss_kib, stderr


def message_problems(entry, stderr):
    """What is unclear about the error message in `stderr`."""
    problems = []
    names = [entry.get("names") or os.path.basename(entry["path"])]
    if entry.get("names"):
        names.append(os.path.basename(entry["path"]))
    lines = [l for l in stderr.splitlines() if "warning:" not in l and not l.startswith("  in ")]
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
    if entry["path"].endswith(".ini") and ".ini:" in line and not re.search(r"\.ini:\d+:", line):
        problems.append("INI error without :LINE: '%s'" % line[:160])
    # The text after the file name, its :LINE:COL: and "error:" must say something.
    name = next(n for n in names if n in line)
    tail = line[line.index(name) + len(name):]
    if tail.startswith(":"):  # a location: the message follows it
        tail = re.sub(r"^(:\d+)*:\s*(error:)?", "", tail).strip()
    else:  # the name inside the message: the rest of the line is the message
        tail = line.replace(name, "").replace("lucent render:", "").strip(" :'")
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
    ap.add_argument("--timeout", type=float, default=240.0,
                    help="wall seconds before a kill (the CPU bound kills first)")
    ap.add_argument("--cpu-limit", type=float, default=10.0, help="CPU seconds allowed")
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
    sanitized = under_sanitizer(lucent)
    left_out = [e for e in todo if sanitized and e.get("slow")]
    todo = [e for e in todo if e not in left_out]
    for e in left_out:
        print("left out under the sanitizer (slow): %s [%s]" % (e["path"], e["slow"]))
    limit_as = 0 if sanitized else 8 << 30
    scale = cpu_scale(sanitized)
    max_rss = args.max_rss_mib * 1024
    slowest = (0.0, "")
    biggest = (0, "")
    with tempfile.TemporaryDirectory(prefix="lucent-hostile-") as tmp:
        with concurrent.futures.ThreadPoolExecutor(args.jobs) as pool:
            futures = [pool.submit(run_one, e, lucent, tmp, args.timeout, args.cpu_limit,
                                   max_rss, limit_as, scale)
                       for e in todo]
            for fut in concurrent.futures.as_completed(futures):
                entry, problems, elapsed, rss, stderr = fut.result()
                slowest = max(slowest, (elapsed, entry["path"]))
                biggest = max(biggest, (rss, entry["path"]))
                first = next((l for l in stderr.splitlines() if l.strip()), "")
                if problems:
                    failures += 1
                    print("FAIL %s (%.2f s CPU, %d MiB): %s\n     stderr: %s" % (
                        entry["path"], elapsed, rss // 1024, "; ".join(problems), first[:300]))
                elif args.verbose:
                    print("ok   %s (%.2f s CPU, %d MiB): %s" % (entry["path"], elapsed, rss // 1024,
                                                            first[:200]))
    print("%d inputs, %d failed%s; slowest %.2f s CPU (%s), largest peak RSS %d MiB (%s)%s" % (
        len(todo), failures,
        ", %d slow ones left out (sanitizer)" % len(left_out) if left_out else "", slowest[0], slowest[1], biggest[0] // 1024, biggest[1],
        "" if limit_as else "; RLIMIT_AS not set (sanitizer build)"))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
