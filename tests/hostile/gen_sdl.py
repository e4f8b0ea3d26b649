# The hostile corpus's SDL inputs (tests/hostile/sdl), written by generate.py.
import os
import random

from corpus_util import put, support, read, entries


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
