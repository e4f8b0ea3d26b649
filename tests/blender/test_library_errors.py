"""ctest blender.library_missing / blender.library_broken: the addon pointed at
a library that does not exist (LUCENT_LIBRARY=/nonexistent/liblucent.so.0)
or at a garbage file must still install and register, and a render must fail
clearly: bpy.ops.render.render raises RuntimeError whose message says what
is wrong with the library, no image is written as a render, and Blender
goes on (this script reaching its end and Blender exiting 0; run.py reports
a crash as a failure).

  run.py test_library_errors.py -- --zip Z --out DIR missing|broken
"""

import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import bpy  # noqa: E402
import harness  # noqa: E402
import scenes  # noqa: E402


def main():
    args = harness.parse_args(lambda ap: ap.add_argument("mode", choices=("missing", "broken")))
    if args.mode == "missing":
        path = "/nonexistent/liblucent.so.0"
    else:
        path = os.path.join(args.out, "garbage-liblucent.so.0")
        with open(path, "wb") as f:
            f.write(b"this is not an ELF shared object\n" * 64)
    # Set before the addon is installed, so whenever it loads the library it
    # sees this path.
    os.environ["LUCENT_LIBRARY"] = path
    harness.install_addon(args.zip)

    sc = scenes.build("light_point")
    harness.common_render_settings(sc, 64, 48)
    harness.use_lucent(sc, 4, 'PATH')
    out = os.path.join(args.out, f"library_{args.mode}.exr")
    message = None
    try:
        harness.render_to(out)
    except RuntimeError as e:
        message = str(e)
    harness.log(f"render operator error: {message!r}")
    harness.check(message is not None,
                  f"with LUCENT_LIBRARY={path} ({args.mode}) the render operator did not fail")
    text = message.lower()
    harness.check("librar" in text or "liblucent" in text,
                  f"the error does not say it is about the library: {message!r}")
    harness.check(path in message or os.path.basename(path) in message,
                  f"the error does not name the library path {path}: {message!r}")
    harness.check(not os.path.exists(out), f"an image was written as the render: {out}")
    try:
        engine = harness.engine_module()
        info = engine.last_render_info()
        harness.log(f"last_render_info: {info}")
        harness.check(info is None or info.get("status") == 'ERROR',
                      f"last_render_info status after a library failure: {info}")
    except ImportError as e:
        harness.fail(f"lucent.engine cannot be imported without the library: {e}")
    # Blender is still usable: a Cycles render in the same process works.
    harness.use_cycles(sc, 4)
    cyc = os.path.join(args.out, f"library_{args.mode}_cycles.exr")
    harness.render_to(cyc)
    harness.check(os.path.isfile(cyc), "Cycles could not render after the failed Lucent render")
    harness.figure(f"library_{args.mode}.message", message.strip().replace("\n", " | "))
    harness.finish()


main()
