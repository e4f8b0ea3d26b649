# Running and measuring one render for `lucent bench`: wall time and the
# child's peak RSS (GNU time's %M, else wait4), the renderer's own times (Lucent's --stats-json
# "seconds" and "build_seconds"; POV-Ray's "Parse Time" and "Trace Time"
# statistics lines on stderr), and the error of an image against a reference
# through `lucent diff --json`.
"""Measurement helpers of the bench: run_measured, render commands, diff."""

import json
import os
import re
import struct
import subprocess
import tempfile
import threading
import time
import zlib


class BenchError(Exception):
    pass


# The renderer runs under /usr/bin/time, whose %M is its peak RSS: a child
# forked from this Python process reports at least Python's own peak RSS
# after its exec (Linux keeps the larger maxrss across execve, and wait4
# merges a child's descendants' into it), so every render under ~17 MiB read
# as ~17 MiB. time forks the renderer from its own ~1.5 MiB process.
_TIME = "/usr/bin/time" if os.access("/usr/bin/time", os.X_OK) else None


# POV-Ray 3.7's statistics (stderr, shown even with -V): e.g.
#   "  Parse Time:       0 hours  0 minutes  0 seconds (0.002 seconds)"
_POV_TIME = re.compile(
    r"^\s*(Parse|Bounding|Photon|Radiosity|Trace) Time:.*\((\d+(?:\.\d*)?) seconds\)",
    re.MULTILINE)


def povray_times(stderr_text):
    """{'parse': s, 'bounding': s, 'trace': s, ...} from POV-Ray's statistics."""
    return {m.group(1).lower(): float(m.group(2)) for m in _POV_TIME.finditer(stderr_text)}


def run_measured(cmd, cwd, stats_json=None, timeout=None):
    """Runs cmd. Returns {'wall', 'rss_mib', 'render', 'build', 'cpu'}: wall
    seconds, the child's peak RSS in MiB, the renderer's own render and
    scene-build seconds (None when it did not say) and the child's CPU seconds
    (user + system, all threads). Raises BenchError on failure, and when
    it runs past timeout seconds (then it is killed)."""
    start = time.perf_counter()
    with tempfile.TemporaryFile() as err_file, tempfile.NamedTemporaryFile("r") as rss_file:
        launch = [_TIME, "-f", "%M", "-o", rss_file.name] if _TIME else []
        p = subprocess.Popen(launch + cmd, cwd=cwd, stdout=subprocess.DEVNULL, stderr=err_file,
                             start_new_session=bool(timeout))  # killpg: time and renderer
        timer = threading.Timer(timeout, os.killpg, (p.pid, 9)) if timeout else None
        if timer:
            timer.start()
        try:
            _, status, usage = os.wait4(p.pid, 0)
        finally:
            if timer:
                timer.cancel()
        wall = time.perf_counter() - start
        err_file.seek(0)
        err = err_file.read().decode(errors="replace")
        timed = rss_file.read().split()
    code = os.waitstatus_to_exitcode(status)
    p.returncode = code
    if timeout and code == -9 and wall >= timeout:
        raise BenchError(f"{' '.join(cmd)} ran past {timeout:g} s (killed)")
    if code != 0:
        raise BenchError(f"{' '.join(cmd)} exited with {code}:\n{err[-2000:]}")
    rss_kib = int(timed[-1]) if launch and timed and timed[-1].isdigit() else usage.ru_maxrss
    out = {"wall": wall, "rss_mib": rss_kib / 1024.0, "render": None, "build": None,
           "cpu": usage.ru_utime + usage.ru_stime}
    if stats_json:
        try:
            with open(stats_json) as f:
                s = json.load(f)
            out["render"], out["build"] = float(s["seconds"]), float(s["build_seconds"])
        except (OSError, ValueError, KeyError) as e:
            raise BenchError(f"{' '.join(cmd)}: no statistics in {stats_json}: {e}")
    else:
        t = povray_times(err)
        if "trace" in t:
            out["render"] = t["trace"] + t.get("photon", 0.0) + t.get("radiosity", 0.0)
        if "parse" in t:
            out["build"] = t["parse"] + t.get("bounding", 0.0)
    return out


def sdl_command(renderer, lucent, scene, size, threads, switches, out_png, stats_json=None):
    """The command line of one SDL render; Lucent takes POV-Ray's switches."""
    w, h = size
    common = [f"+W{w}", f"+H{h}", f"+WT{threads}"] + switches
    if renderer == "povray":
        # -V: no progress lines; the statistics (Parse/Trace Time) still come.
        return ["povray", "-D", "-V", "+FN8"] + common + [
            f"+I{os.path.basename(scene['pov'])}", f"+O{out_png}"]
    cmd = [lucent, scene["pov"]] + common + [f"+O{out_png}"]
    if stats_json:
        cmd.append(f"--stats-json={stats_json}")
    return cmd


def write_black_png(path, w, h):
    def chunk(kind, data):
        return (struct.pack(">I", len(data)) + kind + data +
                struct.pack(">I", zlib.crc32(kind + data) & 0xffffffff))
    raw = b"".join(b"\0" + b"\0" * (3 * w) for _ in range(h))
    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0))
                + chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b""))


def diff(lucent, a, b):
    r = subprocess.run([lucent, "diff", a, b, "--json"], capture_output=True, text=True)
    if r.returncode != 0:
        raise BenchError(f"lucent diff {a} {b} failed: {r.stderr.strip()}")
    return json.loads(r.stdout)


def mean_square(lucent, ref_png, size, ref_dir):
    """mean(reference^2) over R, G, B: the RMSE of the reference against black."""
    black = os.path.join(ref_dir, f"black_{size[0]}x{size[1]}.png")
    if not os.path.exists(black):
        write_black_png(black, *size)
    return diff(lucent, black, ref_png)["rmse"] ** 2


ERROR_FLOOR = 1e-9  # relative MSE of identical images, so that log axes work


def error_columns(lucent, png, ref_png, ref_ms):
    """PSNR, SSIM and relative MSE (MSE / mean(reference^2)) of png against ref."""
    d = diff(lucent, png, ref_png)
    rel_mse = d["rmse"] ** 2 / ref_ms if ref_ms > 0 else float("nan")
    return {"psnr_db": d["psnr"], "rel_mse": max(rel_mse, ERROR_FLOOR), "ssim": d["ssim"]}


def lucent_help_mentions(lucent, option):
    """True when `lucent render --help` lists option (e.g. --auto)."""
    r = subprocess.run([lucent, "render", "--help"], capture_output=True, text=True)
    pattern = rf"(^|\s){re.escape(option)}(\s|=|$)"
    return re.search(pattern, r.stdout + r.stderr, re.MULTILINE) is not None
