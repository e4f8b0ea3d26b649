#!/usr/bin/env python3
# Writes the hostile-input corpus (tests/hostile/<format>/<category>/...) and
# its MANIFEST.json: malformed POV-Ray SDL, glTF, GLB, texture and INI files,
# each of which Lucent must refuse with a clear error, quickly and within a
# memory bound (tests/hostile/run_cli.py and test_hostile_capi.cpp check it).
# Deterministic: the same repository gives the same bytes. Run it from
# anywhere; it replaces every generated file and the manifest.
import base64
import json
import os
import random
import shutil
import struct
import sys
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
FORMATS = ["sdl", "gltf", "glb", "textures", "ini"]

entries = []


def put(rel, data, desc, **extra):
    """Writes tests/hostile/<rel> and lists it in the manifest."""
    path = os.path.join(HERE, rel)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    if isinstance(data, str):
        data = data.encode("utf-8")
    with open(path, "wb") as f:
        f.write(data)
    entry = {"path": rel, "category": os.path.dirname(rel), "description": desc}
    entry.update(extra)
    entries.append(entry)


def support(rel, data, desc):
    """A file another input uses (an include, a .bin, an image); not run itself."""
    put(rel, data, desc, support=True)


def read(rel):
    with open(os.path.join(ROOT, rel), "rb") as f:
        return f.read()


# --------------------------------------------------------------------------- SDL
SCENE_HEAD = (
    "camera { location <0, 1, -3> look_at <0, 0, 0> }\n"
    "light_source { <2, 4, -3> color rgb 1 }\n"
)


def sdl(cat, name, body, desc, head=True, **extra):
    put("sdl/%s/%s.pov" % (cat, name), (SCENE_HEAD if head else "") + body, desc, **extra)


def brace_depth(text):
    """Braces open at the end of `text`, outside comments and strings."""
    depth, i, n = 0, 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith("//", i):
            j = text.find("\n", i)
            i = n if j < 0 else j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            i = n if j < 0 else j + 2
            continue
        elif c == '"':
            j = text.find('"', i + 1)
            i = n if j < 0 else j
        elif c == "{":
            depth += 1
        elif c == "}":
            depth -= 1
        i += 1
    return depth


def truncated_sdl():
    sources = [
        "reference/scenes/checker_mirror.pov",
        "reference/scenes/csg_difference_merge.pov",
        "reference/scenes/spot_fade_lights.pov",
        "reference/pov/scenes/mesh2_texture_list.pov",
        "reference/pov/scenes/prism_splines.pov",
        "reference/pov/scenes/lang_macros_rand.pov",
        "reference/pov/scenes/radiosity_cornell_box.pov",
    ]
    for src in sources:
        text = read(src).decode("utf-8")
        base = os.path.splitext(os.path.basename(src))[0]
        for frac in (0.3, 0.5, 0.7, 0.95):
            cut = int(len(text) * frac)
            # Move the cut forward to a point inside a block, so the prefix
            # cannot be a complete scene by chance.
            while cut < len(text) and brace_depth(text[:cut]) <= 0:
                cut += 1
            sdl("truncated", "%s_%d" % (base, int(frac * 100)), text[:cut],
                "%s cut at byte %d of %d, inside a block" % (src, cut, len(text)), head=False)
    # Cut inside a token: mid-number, mid-keyword, mid-string, mid-comment.
    sdl("truncated", "mid_string", 'sphere { 0, 1 pigment { image_map { png "abc', "ends inside a string")
    sdl("truncated", "mid_comment", "sphere { 0, 1 } /* a comment that never", "ends inside /* */")
    sdl("truncated", "mid_vector", "sphere { <1, 2", "ends inside a vector")
    sdl("truncated", "mid_directive", "#decl", "ends inside a directive name")
    sdl("truncated", "mid_macro", "#macro M(A, B)\n sphere { A, B }\n", "a #macro without #end")
    sdl("truncated", "mid_if", "#if (1)\n sphere { 0, 1 }\n", "an #if without #end")
    sdl("truncated", "mid_while", "#declare I = 0;\n#while (I < 3)\n #declare I = I + 1;\n",
        "a #while without #end")
    sdl("truncated", "mid_declare", "#declare R = ", "#declare without a value")
    sdl("truncated", "mid_exponent", "sphere { 0, 1e", "a number ending in its exponent")
    text = read("reference/scenes/checker_mirror.pov").decode("utf-8")
    cut = 700
    while brace_depth(text[:cut]) <= 0:
        cut += 1
    support("sdl/truncated/half.inc", text[:cut],
            "checker_mirror.pov cut at byte %d, inside a block; included by include_truncated.pov" % cut)
    sdl("truncated", "include_truncated", '#include "half.inc"\n',
        "includes a file that ends inside a block", names="half.inc")


def wrong_types_sdl():
    cases = [
        ("sphere_string_centre", 'sphere { "abc", 1 }', "a string as a sphere centre"),
        ("sphere_vector_radius", "sphere { 0, <1, 2, 3> }", "a vector as a radius"),
        ("colour_string", 'sphere { 0, 1 pigment { color "red" } }', "a string as a colour"),
        ("scale_string", 'sphere { 0, 1 scale "2" }', "a string as a scale"),
        ("if_string", '#if ("yes")\n#end\n', "a string as an #if condition"),
        ("while_vector", "#while (<1, 2, 3>)\n#end\n", "a vector as a #while condition"),
        ("string_times_number", '#declare S = "a" * 2;\n', "string arithmetic"),
        ("object_from_float", "#declare F = 5;\nobject { F }\n", "object { } of a float"),
        ("shape_plus_one", "#declare S = sphere { 0, 1 }\n#declare T = S + 1;\n",
         "arithmetic on an object"),
        ("array_string_index", '#declare A = array[3] {1, 2, 3}\n#declare B = A["x"];\n',
         "an array indexed by a string"),
        ("array_index_past_end", "#declare A = array[3] {1, 2, 3}\n#declare B = A[7];\n",
         "an array index past its end"),
        ("array_negative_index", "#declare A = array[3] {1, 2, 3}\n#declare B = A[-1];\n",
         "a negative array index"),
        ("array_uninitialised", "#declare A = array[3]\nsphere { 0, A[1] }\n",
         "an array element never set"),
        ("include_number", "#include 5\n", "#include of a number"),
        ("macro_too_many_args", "#macro M(A) sphere { 0, A } #end\nM(1, 2)\n",
         "a macro called with too many arguments"),
        ("macro_too_few_args", "#macro M(A, B) sphere { A, B } #end\nM(1)\n",
         "a macro called with too few arguments"),
        ("camera_location_object", "camera { location sphere { 0, 1 } }",
         "an object as a camera location"),
        ("triangle_floats", "mesh { triangle { 1, 2 } }", "a triangle with two floats"),
        ("finish_in_pigment", "sphere { 0, 1 pigment { phong 1 } }", "a finish keyword in a pigment"),
        ("undefined_identifier", "sphere { Centre, 1 }", "an identifier never declared"),
        ("texture_as_colour", "#declare T = texture { pigment { rgb 1 } }\n"
         "sphere { 0, 1 pigment { color T } }", "a texture where a colour goes"),
        ("function_of_string", '#declare F = function(x) { x * 2 }\n#declare V = F("a");\n',
         "a function called with a string"),
        ("vector_too_long_index", "#declare V = <1, 2, 3>;\n#declare W = V.t;\n",
         "the .t component of a 3-vector"),
        ("mesh2_bad_face_index", "mesh2 { vertex_vectors { 3, <0,0,0>, <1,0,0>, <0,1,0> }\n"
         " face_indices { 1, <0, 1, 7> } }", "a mesh2 face naming vertex 7 of 3"),
        ("mesh2_negative_face_index", "mesh2 { vertex_vectors { 3, <0,0,0>, <1,0,0>, <0,1,0> }\n"
         " face_indices { 1, <0, -1, 2> } }", "a mesh2 face naming vertex -1"),
        ("division_by_zero", "#declare X = 1 / 0;\nsphere { 0, X }\n", "division by zero"),
        ("sqrt_negative", "sphere { 0, sqrt(-1) }", "sqrt of a negative number"),
        ("number_overflow", "sphere { 0, 1e999999 }", "a number too large for a double"),
    ]
    for name, body, desc in cases:
        sdl("wrong_types", name, body + "\n", desc)
    sdl("wrong_types", "mesh2_texture_index", "mesh2 { vertex_vectors { 3, <0,0,0>, <1,0,0>, <0,1,0> }\n"
        " texture_list { 1, texture { pigment { rgb 1 } } }\n face_indices { 1, <0, 1, 2>, 5 } }\n",
        "a mesh2 face naming texture 5 of 1", expect="render",
        why="the index is bounds-checked and the face keeps the mesh's texture (lenient, no warning)")


def deep_nesting_sdl():
    n = 100000
    sdl("deep_nesting", "parens", "sphere { 0, " + "(" * n + "1" + ")" * n + " }\n",
        "%d nested parentheses" % n)
    m = 20000
    sdl("deep_nesting", "unions", "union { " * m + "sphere { 0, 1 }" + " }" * m + "\n",
        "%d nested unions" % m)
    sdl("deep_nesting", "braces_only", "{" * n + "\n", "%d bare opening braces" % n)
    sdl("deep_nesting", "ifs", "#if (1)\n" * m + "sphere { 0, 1 }\n" + "#end\n" * m,
        "%d nested #if" % m, expect="render",
        why="a valid scene: #if nesting is kept in a list, not on the stack, and renders")
    sdl("deep_nesting", "ifs_unclosed", "#if (1)\n" * m + "sphere { 0, 1 }\n" + "#end\n" * (m - 1),
        "%d nested #if, one #end short" % m)
    sdl("deep_nesting", "vectors", "sphere { " + "<" * n + "1" + ">" * n + ", 1 }\n",
        "%d nested vector brackets" % n)
    sdl("deep_nesting", "unary_minus", "sphere { 0, " + "-" * n + "1 }\n",
        "%d unary minus signs" % n)
    sdl("deep_nesting", "not", "#if (" + "!" * n + "1)\n#end\n", "%d logical nots" % n)
    sdl("deep_nesting", "objects", "object { " * m + "sphere { 0, 1 }" + " }" * m + "\n",
        "%d nested object { }" % m)
    sdl("deep_nesting", "function",
        "#declare F = function { " + "sin(" * 10000 + "x" + ")" * 10000 + " }\n",
        "a function of 10000 nested sin()")
    sdl("deep_nesting", "pigment_maps",
        "sphere { 0, 1 pigment { " + "gradient x pigment_map { [0 " * 10000 + "rgb 1" +
        "] } " * 10000 + "} }\n", "10000 nested pigment_map entries")
    sdl("deep_nesting", "arrays", "#declare A = " + "array[1] { " * m + "1" + " }" * m + "\n",
        "%d nested array initialisers" % m)


def huge_counts_sdl():
    v3 = "<0,0,0>, <1,0,0>, <0,1,0>"
    cases = [
        ("mesh2_vertices", "mesh2 { vertex_vectors { 1000000000, %s } face_indices { 1, <0,1,2> } }" % v3,
         "mesh2 declaring 10^9 vertices and giving 3"),
        ("mesh2_faces", "mesh2 { vertex_vectors { 3, %s } face_indices { 2000000000, <0,1,2> } }" % v3,
         "mesh2 declaring 2*10^9 faces and giving 1"),
        ("mesh2_normals", "mesh2 { vertex_vectors { 3, %s } normal_vectors { 4000000000, <0,1,0> }"
         " face_indices { 1, <0,1,2> } }" % v3, "mesh2 declaring 4*10^9 normals"),
        ("mesh2_negative", "mesh2 { vertex_vectors { -5, %s } face_indices { 1, <0,1,2> } }" % v3,
         "mesh2 declaring -5 vertices"),
        ("mesh2_nan_count", "mesh2 { vertex_vectors { 0/0, %s } }" % v3, "a NaN count"),
        ("array_huge", "#declare A = array[1000000000];\n", "an array of 10^9 elements"),
        ("array_2d_huge", "#declare A = array[100000][100000];\n", "an array of 10^10 elements"),
        ("array_negative", "#declare A = array[-1];\n", "an array of -1 elements"),
        ("array_nested_fill", "#declare A = array[1000];\n#for (I, 0, 999)\n"
         " #declare A[I] = array[9000000];\n#end\n", "1000 arrays of 9*10^6 elements"),
        ("polygon_points", "polygon { 1000000000, <0,0>, <1,0>, <0,1> }",
         "polygon declaring 10^9 points"),
        ("prism_points", "prism { linear_sweep linear_spline 0, 1, 1000000000, <0,0>, <1,0>, <0,1> }",
         "prism declaring 10^9 points"),
        ("lathe_points", "lathe { linear_spline 2000000000, <0,0>, <1,1> }",
         "lathe declaring 2*10^9 points"),
        ("sor_points", "sor { 1000000000, <0,0>, <1,1>, <1,2>, <0,3> }", "sor declaring 10^9 points"),
        ("substr_length", '#declare S = substr("abc", 1, 1000000000);\n', "substr() past the end"),
        ("concat_doubling", '#declare S = "xxxxxxxx";\n#for (I, 0, 40)\n'
         ' #declare S = concat(S, S);\n#end\n', "a string doubled 41 times (2^44 bytes)"),
        ("union_of_copies", "#declare U = sphere { 0, 1 }\n#for (I, 0, 40)\n"
         " #declare U = union { object { U } object { U translate x } }\n#end\nobject { U }\n",
         "a union doubled 41 times (2^41 spheres)"),
        ("blob_components", "#declare B = blob { threshold 0.5\n#for (I, 0, 9999999)\n"
         " sphere { <I, 0, 0>, 1, 1 }\n#end\n}\n", "a blob of 10^7 components"),
        ("loop_spheres", "#for (I, 0, 999999)\n sphere { <I, 0, 0>, 1 }\n#end\n",
         "10^6 spheres from a loop"),
        ("image_size", "#declare W = image_width * 1e9;\n#declare A = array[W];\n",
         "an array sized from image_width"),
        ("height_field_function", "height_field { function 100000, 100000 { x } }",
         "a height_field function of 10^10 samples"),
        ("area_light_grid", "plane { y, -1 pigment { rgb 1 } }\n"
         "light_source { <0, 3, 0>, 1 area_light x, z, 100000, 100000 }",
         "an area light of 10^10 lights over a plane"),
    ]
    for name, body, desc in cases:
        sdl("huge_counts", name, body + "\n", desc)


def recursion_sdl():
    d = "sdl/recursive_include/"
    put(d + "self.pov", SCENE_HEAD + '#include "self.pov"\n', "includes itself")
    support(d + "ping.inc", '#include "pong.inc"\n', "includes pong.inc")
    support(d + "pong.inc", '#include "ping.inc"\n', "includes ping.inc")
    put(d + "ping_pong.pov", SCENE_HEAD + '#include "ping.inc"\n', "ping.inc and pong.inc include each other",
        names="ping.inc")
    for i in range(40):
        nxt = '#include "chain_%02d.inc"\n' % (i + 1) if i < 39 else "sphere { 0, 1 }\n"
        support(d + "chain_%02d.inc" % i, nxt, "link %d of a 40-file include chain" % i)
    put(d + "chain.pov", SCENE_HEAD + '#include "chain_00.inc"\n',
        "a chain of 40 includes, past the depth limit", names="chain_")
    put(d + "missing.pov", SCENE_HEAD + '#include "no_such_file.inc"\n', "includes a missing file")
    put(d + "directory.pov", SCENE_HEAD + '#include "."\n', "includes a folder")
    put(d + "escape_root.pov", SCENE_HEAD + '#include "/etc/passwd"\n',
        "includes a file outside the include folders")
    put(d + "escape_dotdot.pov", SCENE_HEAD + '#include "../../../../../../../etc/passwd"\n',
        "includes ../ out of the include folders")
    put(d + "dev_zero.pov", SCENE_HEAD + '#include "/dev/zero"\n', "includes /dev/zero")
    put(d + "macro_include.pov", SCENE_HEAD + '#macro Inc() #include "macro_include.pov" #end\nInc()\n',
        "a macro that includes the scene that calls it")

    d = "sdl/recursive_macro/"
    put(d + "direct.pov", SCENE_HEAD + "#macro M() M() #end\nM()\n", "a macro calling itself")
    put(d + "mutual.pov", SCENE_HEAD + "#macro A() B() #end\n#macro B() A() #end\nA()\n",
        "two macros calling each other")
    put(d + "growing.pov", SCENE_HEAD + "#macro M(S) M(concat(S, S)) #end\nM(\"ab\")\n",
        "a recursive macro doubling a string each call")
    put(d + "in_expression.pov", SCENE_HEAD + "#macro M(X) (M(X + 1) + 1) #end\nsphere { 0, M(0) }\n",
        "a recursive macro inside an expression")
    put(d + "fork.pov", SCENE_HEAD + "#macro F(N) #if (N < 60) F(N + 1) F(N + 1) #end #end\nF(0)\n",
        "a macro calling itself twice, 60 levels deep (2^60 calls)")
    put(d + "in_object.pov", SCENE_HEAD + "#macro M() union { sphere { 0, 1 } M() } #end\nobject { M() }\n",
        "a recursive macro building nested unions")
    put(d + "redefine.pov", SCENE_HEAD + "#macro M() #macro M() M() #end M() #end\nM()\n",
        "a macro that redefines itself and recurses")
    put(d + "function_recursion.pov",
        SCENE_HEAD + "#declare F = function(x) { x }\n#undef F\n#declare F = function(x) { F(x) }\n"
        "#declare V = F(1);\n", "a function referring to itself")


def loops_sdl():
    cases = [
        ("while_true", "#while (1)\n#end\n", "an empty #while (1)"),
        ("while_counter_never_moves", "#declare I = 0;\n#while (I < 10)\n #declare J = I + 1;\n#end\n",
         "a #while whose counter never changes"),
        ("for_step_zero", "#for (I, 0, 10, 0)\n#end\n", "#for with step 0"),
        ("for_step_lost", "#for (I, 1e300, 2e300, 1)\n#end\n",
         "#for whose step is lost in rounding (1e300 + 1 == 1e300)"),
        ("for_huge_range", "#for (I, 0, 1e18)\n#end\n", "#for over 10^18 values"),
        ("for_nan", "#for (I, 0, 0/0)\n#end\n", "#for to NaN"),
        ("while_spheres", "#while (true)\n sphere { 0, 1 }\n#end\n", "a #while (true) adding spheres"),
        ("while_in_macro", "#macro Spin() #while (1) #end #end\nSpin()\n", "an endless loop inside a macro"),
        ("while_reset", "#for (I, 0, 10)\n #declare I = 0;\n#end\n",
         "#for whose body resets its own counter"),
        ("switch_loop", "#declare I = 0;\n#while (I < 1)\n #switch (I)\n  #case (5) #declare I = 2;"
         " #break\n #end\n#end\n", "a #while around a #switch that never matches"),
    ]
    for name, body, desc in cases:
        sdl("infinite_loop", name, body, desc)


def non_utf8_sdl():
    d = "sdl/non_utf8/"
    put(d + "latin1_comment.pov", SCENE_HEAD.encode() + b"// caf\xe9 cr\xe8me\nsphere { 0, 1 }\n",
        "Latin-1 bytes in a // comment", expect="render",
        why="POV-Ray ignores comment bytes; the scene is valid and must render (no warning needed)")
    put(d + "latin1_block_comment.pov", SCENE_HEAD.encode() + b"/* \xff\xfe\x80 */ sphere { 0, 1 }\n",
        "invalid UTF-8 in a /* */ comment", expect="render",
        why="comment bytes are never interpreted; the scene is valid")
    put(d + "latin1_identifier.pov", SCENE_HEAD.encode() + b"#declare R\xe9 = 1;\nsphere { 0, R\xe9 }\n",
        "a Latin-1 byte inside an identifier")
    put(d + "bare_high_bytes.pov", SCENE_HEAD.encode() + b"sphere { 0, 1 } \x80\x81\x82\n",
        "stray high bytes between objects")
    put(d + "include_name.pov", SCENE_HEAD.encode() + b'#include "\xff\xfe.inc"\n',
        "an #include name of invalid UTF-8")
    put(d + "utf16le.pov", ("\ufeff" + SCENE_HEAD + "sphere { 0, 1 }\n").encode("utf-16-le"),
        "the scene in UTF-16 with a byte-order mark")
    put(d + "nul_bytes.pov", SCENE_HEAD.encode() + b"sphere { 0,\x00 1 }\n", "a NUL byte in an object")
    put(d + "overlong_slash.pov", SCENE_HEAD.encode() + b"sphere { 0, 1 \xc0\xaf }\n",
        "an overlong UTF-8 encoding")


def binary_sdl():
    rng = random.Random(7)
    for i, size in enumerate((16, 200, 4096, 65536)):
        put("sdl/binary/random_%d.pov" % i, bytes(rng.getrandbits(8) for _ in range(size)),
            "%d pseudo-random bytes" % size)
    put("sdl/binary/zeros.pov", b"\x00" * 4096, "4096 zero bytes")
    put("sdl/binary/ff.pov", b"\xff" * 4096, "4096 0xff bytes")
    put("sdl/binary/elf.pov", b"\x7fELF\x02\x01\x01" + b"\x00" * 57, "an ELF header")
    put("sdl/binary/glb_as_pov.pov", read("reference/cycles/scenes/cornell.glb")[:2000],
        "the start of a .glb named .pov")
    put("sdl/binary/png_as_pov.pov", read("reference/pov/povray/polygon_star.png")[:3000],
        "the start of a PNG named .pov")
    put("sdl/binary/printable_noise.pov",
        "".join(rng.choice("{}<>()#,;.+-*/\"0123456789abcxyz \n") for _ in range(8000)),
        "random SDL punctuation, digits and letters")
    put("sdl/binary/empty.pov", b"", "an empty file", expect="render",
        why="an empty scene is valid SDL (POV-Ray renders it black with a warning)")


def syntax_sdl():
    cases = [
        ("unterminated_string", 'sphere { 0, 1 } #declare S = "abc\n', "a string without its quote"),
        ("unterminated_comment", "/* never closed\nsphere { 0, 1 }\n", "a /* comment never closed"),
        ("extra_close", "sphere { 0, 1 } }\n", "a } with no {"),
        ("stray_end", "#end\n", "#end without a directive"),
        ("stray_else", "#else\n", "#else without #if"),
        ("unknown_directive", "#frobnicate 3\n", "an unknown directive"),
        ("unknown_keyword", "spheroid { 0, 1 }\n", "an unknown keyword"),
        ("two_dots", "sphere { 0, 1.2.3 }\n", "a number with two dots"),
        ("declare_nothing", "#declare = 5;\n", "#declare without a name"),
        ("declare_keyword", "#declare sphere = 5;\n", "#declare of a keyword"),
        ("error_directive", '#error "the scene stops here"\n', "#error"),
        ("local_outside", "#local X = 1;\nsphere { 0, X }\n#undef X\nsphere { 0, X }\n",
         "a #local used after #undef"),
        ("version_future", "#version 99.0;\nsphere { 0, 1 }\n#declare X = ;\n",
         "#version 99 and a #declare of nothing"),
        ("at_sign", "sphere { 0, 1 @ }\n", "a character that is no token"),
        ("backslash", "sphere { 0, 1 \\ }\n", "a backslash"),
    ]
    for name, body, desc in cases:
        sdl("syntax", name, body, desc)


# ------------------------------------------------------------------------ images
def png_chunk(kind, data):
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))


def png(width, height, raw=None, crc_ok=True):
    sig = b"\x89PNG\r\n\x1a\n"
    ihdr = png_chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0))
    if raw is None:
        raw = b"".join(b"\x00" + b"\x80" * (3 * width) for _ in range(height))
    idat = png_chunk(b"IDAT", zlib.compress(raw))
    if not crc_ok:
        idat = idat[:-4] + b"\x00\x00\x00\x00"
    return sig + ihdr + idat + png_chunk(b"IEND", b"")


def images():
    d = "textures/images/"
    good = png(4, 4)
    support(d + "truncated_header.png", good[:20], "a PNG cut inside IHDR")
    ihdr = struct.pack(">IIBBBBB", 100000, 100000, 8, 2, 0, 0, 0)
    support(d + "huge_dimensions.png", b"\x89PNG\r\n\x1a\n" + png_chunk(b"IHDR", ihdr) +
            png_chunk(b"IDAT", zlib.compress(b"\x00" * 64)) + png_chunk(b"IEND", b""),
            "a PNG claiming 100000x100000 pixels with 64 bytes of data")
    support(d + "bad_crc.png", png(4, 4, crc_ok=False), "a PNG whose IDAT CRC is wrong")
    support(d + "garbage_idat.png", good[:33] + png_chunk(b"IDAT", b"\x12\x34" * 40) +
            png_chunk(b"IEND", b""), "a PNG whose IDAT is not zlib data")
    support(d + "zero_size.png", b"\x89PNG\r\n\x1a\n" + png_chunk(b"IHDR", struct.pack(
        ">IIBBBBB", 0, 0, 8, 2, 0, 0, 0)) + png_chunk(b"IEND", b""), "a PNG of 0x0 pixels")
    support(d + "short_rows.png", png(4, 4, raw=b"\x00\x80\x80"), "a PNG with too little pixel data")
    support(d + "not_a_png.png", b"GIF89a" + b"\x00" * 40, "a GIF header named .png")
    support(d + "soi_only.jpg", b"\xff\xd8", "a JPEG of only its start-of-image marker")
    support(d + "jpeg_garbage.jpg", b"\xff\xd8\xff\xe0\x00\x10JFIF\x00" + bytes(range(256)) * 4,
            "a JPEG header followed by garbage")
    support(d + "jpeg_huge.jpg", b"\xff\xd8\xff\xc0\x00\x11\x08\xff\xff\xff\xff\x03\x01\x22\x00"
            b"\x02\x11\x01\x03\x11\x01\xff\xd9", "a JPEG frame header of 65535x65535 and no data")
    sky = read("reference/cycles/scenes/sky.hdr")
    support(d + "truncated.hdr", sky[:len(sky) // 3], "sky.hdr cut at a third")
    support(d + "huge_dimensions.hdr", b"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 200000 +X 200000\n" +
            b"\x02\x02\x00\x10" * 8, "an HDR header of 200000x200000 pixels")
    support(d + "hdr_bad_header.hdr", b"#?RADIANCE\nFORMAT=banana\n\n-Y 2 +X 2\n" + b"\x00" * 16,
            "an HDR of an unknown format")


# -------------------------------------------------------------------------- glTF
def f32(*v):
    return struct.pack("<%df" % len(v), *v)


def base_bin():
    pos = f32(0, 0, 0, 1, 0, 0, 0, 1, 0)
    idx = struct.pack("<3H", 0, 1, 2) + b"\x00\x00"
    return pos + idx


def base_doc(uri=True):
    binary = base_bin()
    doc = {
        "asset": {"version": "2.0"},
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        "nodes": [{"mesh": 0}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
             "min": [0, 0, 0], "max": [1, 1, 0]},
            {"bufferView": 1, "componentType": 5123, "count": 3, "type": "SCALAR"},
        ],
        "bufferViews": [
            {"buffer": 0, "byteOffset": 0, "byteLength": 36},
            {"buffer": 0, "byteOffset": 36, "byteLength": 6},
        ],
        "buffers": [{"byteLength": len(binary)}],
    }
    if uri:
        doc["buffers"][0]["uri"] = "data:application/octet-stream;base64," + \
            base64.b64encode(binary).decode()
    return doc


def gltf(cat, name, edit, desc, compact=False, **extra):
    doc = base_doc()
    edit(doc)
    text = json.dumps(doc, separators=(",", ":")) if compact else json.dumps(doc, indent=1)
    put("gltf/%s/%s.gltf" % (cat, name), text, desc, **extra)


def setp(path, value):
    """An edit that sets doc[path...] = value."""
    def edit(doc):
        node = doc
        for k in path[:-1]:
            node = node[k]
        node[path[-1]] = value
    return edit


def textured(doc, image):
    doc["meshes"][0]["primitives"][0]["material"] = 0
    doc["materials"] = [{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}]
    doc["textures"] = [{"source": 0}]
    doc["images"] = [image]


def gltf_out_of_range():
    P = ["meshes", 0, "primitives", 0]
    cases = [
        ("accessor_position", setp(P + ["attributes", "POSITION"], 9), "POSITION accessor 9 of 2"),
        ("accessor_indices", setp(P + ["indices"], 5), "indices accessor 5 of 2"),
        ("accessor_negative", setp(P + ["indices"], -1), "indices accessor -1"),
        ("accessor_normal", setp(P + ["attributes", "NORMAL"], 2), "NORMAL accessor 2 of 2"),
        ("bufferview", setp(["accessors", 0, "bufferView"], 7), "accessor 0 on bufferView 7 of 2"),
        ("bufferview_negative", setp(["accessors", 1, "bufferView"], -3), "bufferView -3"),
        ("buffer", setp(["bufferViews", 0, "buffer"], 4), "bufferView 0 on buffer 4 of 1"),
        ("material", setp(P + ["material"], 3), "material 3 of none"),
        ("node_in_scene", setp(["scenes", 0, "nodes"], [0, 12]), "scene lists node 12 of 1"),
        ("node_child", setp(["nodes", 0, "children"], [99]), "child node 99 of 1"),
        ("node_negative", setp(["scenes", 0, "nodes"], [-1]), "scene lists node -1"),
        ("mesh", setp(["nodes", 0, "mesh"], 6), "node on mesh 6 of 1"),
        ("camera", setp(["nodes", 0, "camera"], 2), "node on camera 2 of none"),
        ("scene", setp(["scene"], 5), "default scene 5 of 1"),
        ("scene_negative", setp(["scene"], -2), "default scene -2"),
        ("index_value", None, "an index value (vertex 40000) past the 3 vertices"),
        ("sparse_index_value", None, "a sparse index past the accessor's count"),
        ("light", None, "a node on KHR_lights_punctual light 4 of 1"),
    ]
    for name, edit, desc in cases:
        if name == "index_value":
            def edit(doc):
                b = f32(0, 0, 0, 1, 0, 0, 0, 1, 0) + struct.pack("<3H", 0, 40000, 2) + b"\x00\x00"
                doc["buffers"][0]["uri"] = "data:application/octet-stream;base64," + \
                    base64.b64encode(b).decode()
        elif name == "sparse_index_value":
            def edit(doc):
                doc["accessors"][0]["sparse"] = {
                    "count": 1, "indices": {"bufferView": 1, "componentType": 5123},
                    "values": {"bufferView": 0}}
                b = f32(0, 0, 0, 1, 0, 0, 0, 1, 0) + struct.pack("<3H", 900, 1, 2) + b"\x00\x00"
                doc["buffers"][0]["uri"] = "data:application/octet-stream;base64," + \
                    base64.b64encode(b).decode()
        elif name == "light":
            def edit(doc):
                doc["extensionsUsed"] = ["KHR_lights_punctual"]
                doc["extensions"] = {"KHR_lights_punctual": {"lights": [{"type": "point"}]}}
                doc["nodes"].append({"extensions": {"KHR_lights_punctual": {"light": 4}}})
                doc["scenes"][0]["nodes"].append(1)
        gltf("out_of_range_indices", name, edit, desc)
    gltf("out_of_range_indices", "texture",
         lambda d: (textured(d, {"uri": "x.png"}),
                    d["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"].update(index=8)),
         "material on texture 8 of 1")
    gltf("out_of_range_indices", "image",
         lambda d: (textured(d, {"uri": "x.png"}), d["textures"][0].update(source=3)),
         "texture on image 3 of 1")
    gltf("out_of_range_indices", "sampler",
         lambda d: (textured(d, {"uri": "x.png"}), d["textures"][0].update(sampler=5)),
         "texture on sampler 5 of none")
    gltf("out_of_range_indices", "image_bufferview",
         lambda d: textured(d, {"bufferView": 9, "mimeType": "image/png"}),
         "image on bufferView 9 of 2")
    gltf("out_of_range_indices", "texcoord_set",
         lambda d: (textured(d, {"uri": "x.png"}),
                    d["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"].update(texCoord=7)),
         "baseColorTexture on TEXCOORD_7, which the mesh lacks")
    put("gltf/out_of_range_indices/cli_camera.gltf", json.dumps(base_doc()),
        "a valid file rendered with --camera 3 (it has none)", args=["--camera", "3"], capi=False)
    put("gltf/out_of_range_indices/cli_scene.gltf", json.dumps(base_doc()),
        "a valid file rendered with --gltf-scene 4 (it has one)", args=["--gltf-scene", "4"],
        capi=False)


def gltf_buffer_lengths():
    cases = [
        ("bytelength_longer", setp(["buffers", 0, "byteLength"], 4000),
         "buffer byteLength 4000, data 44 bytes"),
        ("bytelength_huge", setp(["buffers", 0, "byteLength"], 10 ** 18), "buffer byteLength 10^18"),
        ("bytelength_negative", setp(["buffers", 0, "byteLength"], -44), "buffer byteLength -44"),
        ("view_past_buffer", setp(["bufferViews", 0, "byteLength"], 400),
         "bufferView 0 of 400 bytes in a 44-byte buffer"),
        ("view_offset_past_buffer", setp(["bufferViews", 1, "byteOffset"], 40),
         "bufferView 1 at byte 40 + 6 in a 44-byte buffer"),
        ("view_offset_overflow", setp(["bufferViews", 1, "byteOffset"], 2 ** 64 - 4),
         "bufferView byteOffset 2^64-4 (wraps around)"),
        ("view_length_overflow", setp(["bufferViews", 0, "byteLength"], 2 ** 63),
         "bufferView byteLength 2^63"),
        ("accessor_count", setp(["accessors", 0, "count"], 1000), "POSITION count 1000 in 36 bytes"),
        ("accessor_count_overflow", setp(["accessors", 0, "count"], 2 ** 62),
         "count 2^62: count * 12 overflows 64 bits"),
        ("accessor_count_overflow_u32", setp(["accessors", 0, "count"], 357913942),
         "count 357913942: count * 12 overflows 32 bits"),
        ("accessor_offset", setp(["accessors", 0, "byteOffset"], 30), "accessor offset 30 in a 36-byte view"),
        ("accessor_offset_huge", setp(["accessors", 0, "byteOffset"], 2 ** 63 + 8),
         "accessor byteOffset 2^63+8"),
        ("stride_too_small", setp(["bufferViews", 0, "byteStride"], 4), "byteStride 4 for VEC3 float"),
        ("stride_too_large", setp(["bufferViews", 0, "byteStride"], 400), "byteStride 400 in 36 bytes"),
        ("stride_unaligned", setp(["bufferViews", 0, "byteStride"], 13), "byteStride 13 (not a multiple of 4)"),
        ("stride_huge", setp(["bufferViews", 0, "byteStride"], 2 ** 40), "byteStride 2^40"),
        ("indices_count", setp(["accessors", 1, "count"], 3000), "3000 indices in 6 bytes"),
        ("indices_not_multiple", setp(["accessors", 1, "count"], 2), "2 indices for triangles"),
        ("sparse_count", None, "sparse count 1000 over a 3-element accessor"),
        ("bad_base64", setp(["buffers", 0, "uri"], "data:application/octet-stream;base64,@@@@!!"),
         "a data: URI that is not base64"),
        ("data_uri_empty", setp(["buffers", 0, "uri"], "data:application/octet-stream;base64,"),
         "an empty data: URI"),
        ("external_short", setp(["buffers", 0, "uri"], "short.bin"), "an external .bin of 10 bytes"),
        ("external_missing", setp(["buffers", 0, "uri"], "missing.bin"), "an external .bin that is not there"),
        ("external_directory", setp(["buffers", 0, "uri"], "."), "a buffer uri naming a folder"),
        ("external_dev_zero", setp(["buffers", 0, "uri"], "/dev/zero"), "a buffer uri of /dev/zero"),
        ("external_escape", setp(["buffers", 0, "uri"], "../../../../../../../etc/hostname"),
         "a buffer uri leaving the file's folder"),
        ("component_type_size", setp(["accessors", 0, "componentType"], 5130),
         "componentType 5130 (double, not glTF)"),
        ("min_max_length", setp(["accessors", 0, "max"], [1]), "a VEC3 accessor with a 1-entry max"),
    ]
    for name, edit, desc in cases:
        if name == "sparse_count":
            def edit(doc):
                doc["accessors"][0]["sparse"] = {
                    "count": 1000, "indices": {"bufferView": 1, "componentType": 5123},
                    "values": {"bufferView": 0}}
        gltf("bad_buffer_lengths", name, edit, desc)
    support("gltf/bad_buffer_lengths/short.bin", base_bin()[:10], "10 bytes of a 44-byte buffer")


def gltf_wrong_types():
    P = ["meshes", 0, "primitives", 0]
    cases = [
        ("accessors_string", setp(["accessors"], "accessors"), "accessors is a string"),
        ("count_string", setp(["accessors", 0, "count"], "3"), "count is a string"),
        ("count_float", setp(["accessors", 0, "count"], 3.5), "count is 3.5"),
        ("component_type_bad", setp(["accessors", 0, "componentType"], 1234), "componentType 1234"),
        ("type_vec7", setp(["accessors", 0, "type"], "VEC7"), "accessor type VEC7"),
        ("position_as_int", setp(["accessors", 0, "componentType"], 5125),
         "POSITION of unsigned ints"),
        ("indices_float", setp(["accessors", 1, "componentType"], 5126), "indices of floats"),
        ("indices_vec3", setp(["accessors", 1, "type"], "VEC3"), "indices of VEC3"),
        ("asset_missing", lambda d: d.pop("asset"), "no asset"),
        ("version_3", setp(["asset", "version"], "3.0"), "asset.version 3.0"),
        ("version_number", setp(["asset", "version"], 2), "asset.version is a number"),
        ("nodes_object", setp(["nodes"], {"a": 1}), "nodes is an object"),
        ("scene_string", setp(["scene"], "main"), "scene is a string"),
        ("matrix_short", setp(["nodes", 0, "matrix"], [1] * 15), "a 15-element matrix"),
        ("matrix_strings", setp(["nodes", 0, "matrix"], ["1"] * 16), "a matrix of strings"),
        ("matrix_singular", setp(["nodes", 0, "matrix"], [0] * 16), "an all-zero matrix"),
        ("translation_string", setp(["nodes", 0, "translation"], "0 0 0"), "translation is a string"),
        ("scale_two", setp(["nodes", 0, "scale"], [1, 2]), "a 2-element scale"),
        ("rotation_zero", setp(["nodes", 0, "rotation"], [0, 0, 0, 0]), "a zero quaternion"),
        ("buffer_uri_number", setp(["buffers", 0, "uri"], 17), "buffer uri is a number"),
        ("mode_99", setp(P + ["mode"], 99), "primitive mode 99"),
        ("attributes_array", setp(P + ["attributes"], [0]), "attributes is an array"),
        ("primitives_empty", setp(["meshes", 0, "primitives"], []), "a mesh with no primitives"),
        ("alpha_mode", lambda d: (d.update(materials=[{"alphaMode": "BANANA"}]),
                                   d["meshes"][0]["primitives"][0].update(material=0)), "alphaMode BANANA"),
        ("base_color_short", lambda d: (d.update(materials=[{"pbrMetallicRoughness": {
            "baseColorFactor": [1, 0]}}]), d["meshes"][0]["primitives"][0].update(material=0)),
            "a 2-element baseColorFactor"),
        ("camera_type", lambda d: (d.update(cameras=[{"type": "fisheye"}]), d["nodes"][0].update(camera=0)),
         "camera type fisheye"),
        ("camera_yfov_negative", lambda d: (d.update(cameras=[{"type": "perspective", "perspective": {
            "yfov": -1, "znear": 0.1}}]), d["nodes"][0].update(camera=0)), "a negative yfov"),
        ("camera_znear_zero", lambda d: (d.update(cameras=[{"type": "perspective", "perspective": {
            "yfov": 0.8, "znear": 0}}]), d["nodes"][0].update(camera=0)), "znear 0"),
        ("camera_ortho_zero", lambda d: (d.update(cameras=[{"type": "orthographic", "orthographic": {
            "xmag": 0, "ymag": 0, "znear": 0, "zfar": 0}}]), d["nodes"][0].update(camera=0)),
            "an orthographic camera of zero size"),
        ("light_type", lambda d: (d.update(extensionsUsed=["KHR_lights_punctual"], extensions={
            "KHR_lights_punctual": {"lights": [{"type": "laser"}]}}),
            d["nodes"][0].update(extensions={"KHR_lights_punctual": {"light": 0}})), "light type laser"),
        ("required_extension", lambda d: d.update(extensionsRequired=["EXT_made_up"],
                                                  extensionsUsed=["EXT_made_up"]),
         "an unknown required extension"),
        ("draco_required", lambda d: d.update(extensionsRequired=["KHR_draco_mesh_compression"],
                                              extensionsUsed=["KHR_draco_mesh_compression"]),
         "Draco required"),
        ("min_strings", setp(["accessors", 0, "min"], ["a", "b", "c"]), "min of strings"),
        ("nan_literal", None, "NaN as a JSON literal in a translation"),
    ]
    for name, edit, desc in cases:
        if name == "nan_literal":
            text = json.dumps(base_doc()).replace('"mesh": 0', '"mesh": 0, "translation": [NaN, 0, 0]')
            put("gltf/wrong_types/nan_literal.gltf", text, desc)
            continue
        gltf("wrong_types", name, edit, desc)
    put("gltf/wrong_types/top_array.gltf", "[1, 2, 3]", "the document is an array")
    put("gltf/wrong_types/top_null.gltf", "null", "the document is null")
    put("gltf/wrong_types/top_string.gltf", '"glTF"', "the document is a string")
    put("gltf/wrong_types/empty_object.gltf", "{}", "an empty object")


def gltf_cycles():
    def nodes(n_list, roots):
        def edit(doc):
            doc["nodes"] = n_list
            doc["scenes"][0]["nodes"] = roots
        return edit
    cases = [
        ("self_parent", nodes([{"mesh": 0, "children": [0]}], [0]), "a node that is its own child"),
        ("two_cycle", nodes([{"mesh": 0, "children": [1]}, {"children": [0]}], [0]),
         "nodes 0 and 1 each other's child"),
        ("long_cycle", nodes([{"children": [(i + 1) % 50]} for i in range(50)], [0]),
         "a cycle through 50 nodes"),
        ("cycle_off_root", nodes([{"children": [1]}, {"children": [2]}, {"mesh": 0, "children": [1]}], [0]),
         "a cycle below the root (1 -> 2 -> 1)"),
        ("two_parents", nodes([{"children": [2]}, {"children": [2]}, {"mesh": 0}], [0, 1]),
         "node 2 the child of two nodes"),
        ("root_is_child", nodes([{"children": [1]}, {"mesh": 0}], [0, 1]),
         "node 1 a scene root and a child of node 0"),
        ("diamond_blowup", nodes([{"children": [i + 1, i + 1]} if i < 60 else {"mesh": 0}
                                  for i in range(61)], [0]),
         "each of 60 nodes lists the next twice (2^60 paths)"),
        ("scene_node_twice", nodes([{"mesh": 0}], [0, 0]), "a scene listing node 0 twice"),
    ]
    for name, edit, desc in cases:
        gltf("cycles", name, edit, desc)


def gltf_misc():
    text = json.dumps(base_doc(), indent=1)
    for frac in (0.1, 0.35, 0.6, 0.85, 0.99):
        put("gltf/truncated/triangle_%d.gltf" % int(frac * 100), text[:int(len(text) * frac)],
            "a valid triangle file cut at %d%%" % int(frac * 100))
    glb = read("reference/cycles/scenes/textured.glb")
    jlen = struct.unpack("<I", glb[12:16])[0]
    js = glb[20:20 + jlen].decode("utf-8").rstrip()
    for frac in (0.2, 0.5, 0.8):
        put("gltf/truncated/textured_json_%d.gltf" % int(frac * 100), js[:int(len(js) * frac)],
            "textured.glb's JSON chunk cut at %d%%" % int(frac * 100))
    n, m = 100000, 30000
    put("gltf/deep_nesting/arrays.gltf", "[" * n + "]" * n, "%d nested JSON arrays" % n)
    put("gltf/deep_nesting/objects.gltf", '{"a":' * m + "1" + "}" * m, "%d nested JSON objects" % m)
    m = 30000
    put("gltf/deep_nesting/in_extras.gltf", text.rstrip()[:-1] + ', "extras": ' + "[" * n + "]" * n + "}",
        "a valid file with %d nested arrays in extras" % n)
    gltf("deep_nesting", "node_chain",
         lambda d: (d.update(nodes=[{"children": [i + 1]} for i in range(4999)] + [{"mesh": 0}])),
         "a chain of 5000 nested nodes (no cycle)", compact=True)
    gltf("huge_counts", "many_nodes_one_mesh",
         lambda d: (d.update(nodes=[{"mesh": 0, "translation": [1.5 * (i % 150), 1.5 * (i // 150), 0]}
                                    for i in range(20000)]),
                    d["scenes"][0].update(nodes=list(range(20000)))),
         "20000 root nodes placing one triangle", expect="render", compact=True,
         why="20000 instances of one triangle is a legal, if large, scene that fits the bounds")
    gltf("huge_counts", "huge_count_small_view", setp(["accessors", 1, "count"], 4 * 10 ** 9),
         "4*10^9 indices declared over 6 bytes")
    gltf("huge_counts", "many_accessors",
         lambda d: d["accessors"].extend([d["accessors"][0]] * 3000) or
         d["meshes"][0]["primitives"][0]["attributes"].update(POSITION=3002),
         "3002 accessors, POSITION one past the last of them", compact=True)
    put("gltf/non_utf8/latin1_name.gltf", text.replace('"mesh": 0', '"mesh": 0, "name": "X"').encode()
        .replace(b'"X"', b'"caf\xe9"'), "a Latin-1 byte in a node name")
    put("gltf/non_utf8/latin1_key.gltf", text.encode().replace(b'"scene"', b'"sc\xe8ne"', 1),
        "a Latin-1 byte in a key")
    put("gltf/non_utf8/utf16.gltf", ("\ufeff" + text).encode("utf-16-le"), "the JSON in UTF-16")
    put("gltf/non_utf8/bad_escape.gltf", text.replace('"2.0"', '"2.0\\ud800"'),
        "a lone surrogate escape in a string")
    rng = random.Random(11)
    for i, size in enumerate((8, 500, 20000)):
        put("gltf/binary/random_%d.gltf" % i, bytes(rng.getrandbits(8) for _ in range(size)),
            "%d pseudo-random bytes" % size)
    put("gltf/binary/empty.gltf", b"", "an empty file")
    put("gltf/binary/zeros.gltf", b"\x00" * 1000, "1000 zero bytes")
    put("gltf/binary/png_as_gltf.gltf", png(4, 4), "a PNG named .gltf")
    # Textures referenced by glTF.
    for img in ("truncated_header.png", "huge_dimensions.png", "bad_crc.png", "garbage_idat.png",
                "zero_size.png", "short_rows.png", "not_a_png.png", "soi_only.jpg",
                "jpeg_garbage.jpg", "jpeg_huge.jpg", "missing_file.png"):
        doc = base_doc()
        textured(doc, {"uri": "../images/" + img})
        put("textures/gltf_refs/%s.gltf" % os.path.splitext(img)[0], json.dumps(doc),
            "a baseColorTexture of textures/images/%s" % img, names=img)
    doc = base_doc()
    textured(doc, {"uri": "data:image/png;base64," + base64.b64encode(png(4, 4)[:40]).decode()})
    put("textures/gltf_refs/data_uri_truncated.gltf", json.dumps(doc), "a truncated PNG in a data: URI")
    put("textures/env/huge_hdr.gltf", json.dumps(base_doc()), "--env of a 200000x200000 HDR header",
        args=["--env", "tests/hostile/textures/images/huge_dimensions.hdr"], capi=False)
    put("textures/env/truncated_hdr.gltf", json.dumps(base_doc()), "--env of a truncated HDR",
        args=["--env", "tests/hostile/textures/images/truncated.hdr"], capi=False)
    put("textures/env/bad_header_hdr.gltf", json.dumps(base_doc()), "--env of an HDR of unknown format",
        args=["--env", "tests/hostile/textures/images/hdr_bad_header.hdr"], capi=False)


# --------------------------------------------------------------------------- GLB
def glb_file(js, binary=None, magic=b"glTF", version=2, length=None, chunks=None):
    if chunks is None:
        js = js + b" " * (-len(js) % 4)
        chunks = [(len(js), 0x4E4F534A, js)]
        if binary is not None:
            binary = binary + b"\x00" * (-len(binary) % 4)
            chunks.append((len(binary), 0x004E4942, binary))
    body = b"".join(struct.pack("<II", n, t) + d for n, t, d in chunks)
    if length is None:
        length = 12 + len(body)
    return magic + struct.pack("<II", version, length) + body


def glb_all():
    doc = base_doc(uri=False)
    js = json.dumps(doc).encode()
    good = glb_file(js, base_bin())
    d = "glb/"
    put(d + "bad_header/magic.glb", b"gLTF" + good[4:], "magic gLTF")
    put(d + "bad_header/version_1.glb", glb_file(js, base_bin(), version=1), "version 1")
    put(d + "bad_header/version_3.glb", glb_file(js, base_bin(), version=3), "version 3")
    put(d + "bad_header/length_huge.glb", glb_file(js, base_bin(), length=0xFFFFFFFF), "length 2^32-1")
    put(d + "bad_header/length_small.glb", glb_file(js, base_bin(), length=8), "length 8")
    put(d + "bad_header/length_short.glb", glb_file(js, base_bin(), length=40), "length 40 (mid-JSON)")
    for n in (0, 4, 11, 12, 19):
        put(d + "bad_header/first_%d_bytes.glb" % n, good[:n], "the first %d bytes of a good .glb" % n)
    pad = js + b" " * (-len(js) % 4)
    b = base_bin()
    put(d + "bad_chunks/json_length_huge.glb", glb_file(None, chunks=[(0x7FFFFFF0, 0x4E4F534A, pad)]),
        "JSON chunk length 2^31-16")
    put(d + "bad_chunks/json_length_max.glb", glb_file(None, chunks=[(0xFFFFFFFF, 0x4E4F534A, pad)]),
        "JSON chunk length 2^32-1")
    put(d + "bad_chunks/json_length_zero.glb", glb_file(None, chunks=[(0, 0x4E4F534A, b"")]),
        "a JSON chunk of 0 bytes")
    put(d + "bad_chunks/json_length_odd.glb", glb_file(None, chunks=[(len(pad) - 1, 0x4E4F534A, pad)]),
        "JSON chunk length not a multiple of 4")
    put(d + "bad_chunks/bin_first.glb", glb_file(None, chunks=[(len(b), 0x004E4942, b),
                                                              (len(pad), 0x4E4F534A, pad)]),
        "the BIN chunk before the JSON chunk")
    put(d + "bad_chunks/json_type_wrong.glb", glb_file(None, chunks=[(len(pad), 0x12345678, pad)]),
        "the first chunk of an unknown type")
    put(d + "bad_chunks/bin_length_huge.glb", glb_file(None, chunks=[(len(pad), 0x4E4F534A, pad),
                                                                    (0xFFFFFF00, 0x004E4942, b)]),
        "BIN chunk length 2^32-256")
    put(d + "bad_chunks/bin_short.glb", glb_file(js, b[:20]), "a BIN chunk of 20 bytes for a 44-byte buffer")
    put(d + "bad_chunks/no_bin.glb", glb_file(js), "a buffer without uri and no BIN chunk")
    put(d + "bad_chunks/json_garbage.glb", glb_file(b"\x01\x02\x03\x04garbage!", b),
        "a JSON chunk of garbage")
    put(d + "bad_chunks/json_not_object.glb", glb_file(b"[1,2,3]", b), "a JSON chunk holding an array")
    put(d + "bad_chunks/two_json.glb", glb_file(None, chunks=[(len(pad), 0x4E4F534A, pad),
                                                             (len(pad), 0x4E4F534A, pad)]),
        "two JSON chunks and no BIN", )
    put(d + "bad_chunks/chunk_header_cut.glb", glb_file(js, b)[:12 + 8 + len(pad) + 4],
        "the BIN chunk header cut in half")
    bigdoc = base_doc(uri=False)
    bigdoc["buffers"][0]["byteLength"] = 0xFFFFFFF0
    put(d + "bad_chunks/buffer_length_vs_bin.glb", glb_file(json.dumps(bigdoc).encode(), b),
        "buffer byteLength 2^32-16 over a 44-byte BIN chunk")
    for src in ("reference/cycles/scenes/cornell.glb", "reference/cycles/scenes/textured.glb"):
        data = read(src)
        base = os.path.splitext(os.path.basename(src))[0]
        for frac in (0.05, 0.3, 0.6, 0.9, 0.999):
            cut = int(len(data) * frac)
            put(d + "truncated/%s_%d.glb" % (base, int(frac * 1000)), data[:cut],
                "%s cut at byte %d of %d" % (src, cut, len(data)))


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
# Inputs that need the scene-memory budget (helper "limits"): they stop with a
# clear error only after more than 1 GiB. The runner reports them as KNOWN and
# fails them only for a crash.
KNOWN = {
    "sdl/huge_counts/loop_spheres.pov": "10^6 spheres take about 1.5 KiB each: 1.5 GiB",
    "sdl/infinite_loop/while_spheres.pov": "the loop limit stops it after 10^6 spheres, 1.5 GiB",
    "sdl/huge_counts/union_of_copies.pov": "each union copies its children: 2^41 spheres, GiBs before "
                                           "PovOptions::max_scene_bytes (4 GiB) would stop it",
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
        if p in KNOWN:
            e["known"] = KNOWN[p]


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
        json.dump({"comment": "Written by generate.py; every file under the format folders is listed.",
                   "files": entries}, f, indent=1)
        f.write("\n")
    run = [e for e in entries if not e.get("support")]
    print("%d inputs, %d support files" % (len(run), len(entries) - len(run)))


if __name__ == "__main__":
    sys.exit(main())
