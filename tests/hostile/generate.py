#!/usr/bin/env python3
# Writes the hostile-input corpus (tests/hostile/<format>/<category>/...) and
# its MANIFEST.json: malformed POV-Ray SDL, glTF, GLB, texture and INI files,
# each of which Lucent must refuse with a clear error, quickly and within a
# memory bound (tests/hostile/run_cli.py and test_hostile_capi.cpp check it).
# Deterministic: the same repository gives the same bytes. Run it from
# anywhere; it replaces every generated file and the manifest.
# The inputs are written by gen_sdl.py and gen_gltf.py; the INI inputs, the
# manifest's per-file expectations and main() are here.
import json
import os
import random
import shutil
import sys

from corpus_util import HERE, put, support, read, entries, FORMATS
from gen_sdl import (
    SCENE_HEAD,
    truncated_sdl,
    wrong_types_sdl,
    deep_nesting_sdl,
    huge_counts_sdl,
    recursion_sdl,
    loops_sdl,
    non_utf8_sdl,
    binary_sdl,
    syntax_sdl)
from gen_gltf import (
    images,
    gltf_out_of_range,
    gltf_buffer_lengths,
    gltf_wrong_types,
    gltf_cycles,
    gltf_misc,
    glb_all)


# --------------------------------------------------------------------------- INI
def ini_all():
    d = "ini/"
    support("ini/sdl_ok.pov", SCENE_HEAD + "sphere { 0, 1 }\n", "a valid scene the INI files name")
    cases = [
        ("width_text", "Input_File_Name=sdl_ok.pov\nWidth=abc\n", "Width=abc"),
        ("width_negative", "Input_File_Name=sdl_ok.pov\nWidth=-5\n", "Width=-5"),
        ("width_huge", "Input_File_Name=sdl_ok.pov\nWidth=99999999999\n", "Width=99999999999"),
        ("antialias_threshold", "Input_File_Name=sdl_ok.pov\nAntialias_Threshold=banana\n",
         "Antialias_Threshold=banana"),
        ("missing_scene", "Input_File_Name=no_such_scene.pov\n", "names a scene that is not there"),
        ("self_include", "self_include.ini\nInput_File_Name=sdl_ok.pov\n", "an INI file naming itself"),
        ("declare_bad", "Input_File_Name=sdl_ok.pov\nDeclare=\n", "Declare= without NAME=VALUE"),
        ("section_bad", "[unclosed\nInput_File_Name=sdl_ok.pov\nWidth=zz\n", "a [section without ]"),
        ("switch_bad", "Input_File_Name=sdl_ok.pov\n+Wxyz\n", "+Wxyz"),
        ("bad_scene", "Input_File_Name=broken.pov\n", "names a scene with a syntax error"),
    ]
    support("ini/broken.pov", SCENE_HEAD + "sphere { 0, 1 \n", "a scene missing its }")
    for name, body, desc in cases:
        put(d + name + ".ini", body, desc, capi=False, cli="pov")
    put(d + "binary.ini", bytes(random.Random(5).getrandbits(8) for _ in range(600)),
        "600 pseudo-random bytes", capi=False, cli="pov")


# Inputs that load (exit 0) although they are malformed: tinygltf takes a
# member of the wrong type, or -1, as "not given" and uses the default. Each
# is a leniency, not a crash; listed so that a change is noticed.
LENIENT = {
    "gltf/out_of_range_indices/accessor_negative.gltf": "tinygltf reads indices -1 as 'not given': the triangle renders unindexed",
    "gltf/out_of_range_indices/scene_negative.gltf": "tinygltf reads scene -1 as 'not given': scene 0 renders",
    "gltf/wrong_types/attributes_array.gltf": "tinygltf skips attributes that are not an object; the primitive has no POSITION and is left out",
    "gltf/wrong_types/base_color_short.gltf": "tinygltf keeps the default baseColorFactor when it has the wrong length",
    "gltf/wrong_types/camera_znear_zero.gltf": "znear 0 is outside the spec but harmless: the camera starts at the lens",
    "gltf/wrong_types/matrix_singular.gltf": "a zero matrix places nothing; Lucent warns 'singular transform' and renders the rest",
    "gltf/wrong_types/matrix_strings.gltf": "tinygltf ignores a matrix of strings (the identity is used)",
    "gltf/wrong_types/min_strings.gltf": "min/max are not used by Lucent; tinygltf ignores strings there",
    "gltf/wrong_types/position_as_int.gltf": "integer positions are what KHR_mesh_quantization allows; they are read as numbers",
    "gltf/wrong_types/primitives_empty.gltf": "a mesh without primitives places nothing; the rest renders",
    "gltf/wrong_types/scene_string.gltf": "tinygltf ignores a scene that is not a number and uses scene 0",
    "gltf/wrong_types/translation_string.gltf": "tinygltf ignores a translation that is not an array (no translation)",
    "gltf/bad_buffer_lengths/min_max_length.gltf": "min/max are not used by Lucent; their length is not checked",
    "gltf/bad_buffer_lengths/indices_not_multiple.gltf": "the incomplete last triangle is dropped, as renderers do",
}
# INI errors are command-line errors: exit status 2, as for a bad --width.
INI_EXIT_2 = ["width_text", "width_negative", "width_huge", "antialias_threshold", "self_include",
              "declare_bad", "section_bad", "switch_bad"]
# The error names another file than the input (or the offending text).
NAMES = {
    "ini/bad_scene.ini": "broken.pov",
    "ini/missing_scene.ini": "no_such_scene.pov",
    "ini/binary.ini": "cannot open scene",
    "textures/env/huge_hdr.gltf": "huge_dimensions.hdr",
    "textures/env/truncated_hdr.gltf": "truncated.hdr",
    "textures/env/bad_header_hdr.gltf": "hdr_bad_header.hdr",
}
# Inputs that the limits stop only after more than the default 10 s of CPU.
CPU_LIMIT = {
    "sdl/recursive_macro/fork.pov": (30, "2^60 macro calls are stopped by the 50,000,000-token limit "
                                         "(PovOptions::max_tokens), about 10-14 s of CPU here"),
}
# Inputs that run to a limit for more than 2 s of CPU in the release build
# (measured on the 2-core CI machine; 30-90 s each under ASan, twice: the CLI
# and the in-process test). A sanitizer build leaves them out: they test the
# limits, which the release build checks with every bound, and the code they
# run (loops, macro calls, object lists) is run by the quick inputs too.
SLOW = {
    "sdl/recursive_macro/fork.pov": "2^60 macro calls, up to the token limit: 14 s",
    "sdl/huge_counts/loop_spheres.pov": "10^6 spheres, up to the memory budget: 5 s",
    "sdl/infinite_loop/while_spheres.pov": "spheres without end, up to the memory budget: 5 s",
    "sdl/infinite_loop/switch_loop.pov": "10^6 iterations, up to the loop limit: 4 s",
    "sdl/huge_counts/blob_components.pov": "a #for of 10^7 blob components, up to the loop limit: 3.6 s",
    "sdl/infinite_loop/while_counter_never_moves.pov": "10^6 iterations, up to the loop limit: 2.8 s",
}


def annotate():
    for e in entries:
        p = e["path"]
        if p in LENIENT:
            e["expect"], e["why"] = "render", LENIENT[p]
        if p.startswith("ini/") and os.path.splitext(os.path.basename(p))[0] in INI_EXIT_2:
            e["exit"] = 2
        if p in NAMES:
            e["names"] = NAMES[p]
        if p in CPU_LIMIT:
            e["cpu_limit"], e["cpu_why"] = CPU_LIMIT[p]
        if p in SLOW:
            e["slow"] = SLOW[p]


def main():
    for f in FORMATS:
        shutil.rmtree(os.path.join(HERE, f), ignore_errors=True)
    truncated_sdl()
    wrong_types_sdl()
    deep_nesting_sdl()
    huge_counts_sdl()
    recursion_sdl()
    loops_sdl()
    non_utf8_sdl()
    binary_sdl()
    syntax_sdl()
    images()
    gltf_out_of_range()
    gltf_buffer_lengths()
    gltf_wrong_types()
    gltf_cycles()
    gltf_misc()
    glb_all()
    ini_all()
    annotate()
    entries.sort(key=lambda e: e["path"])
    seen = set()
    for e in entries:
        assert e["path"] not in seen, e["path"]
        seen.add(e["path"])
    with open(os.path.join(HERE, "MANIFEST.json"), "w") as f:
        # One entry per line, so a review sees one line per input.
        f.write('{"comment": "Written by generate.py; every file under the format folders is '
                'listed.",\n "files": [\n')
        f.write(",\n".join("  " + json.dumps(e) for e in entries))
        f.write("\n ]\n}\n")
    run = [e for e in entries if not e.get("support")]
    print("%d inputs, %d support files" % (len(run), len(entries) - len(run)))


if __name__ == "__main__":
    sys.exit(main())
