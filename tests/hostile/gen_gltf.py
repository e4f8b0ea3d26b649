# The hostile corpus's images, glTF and GLB inputs (tests/hostile/textures,
# gltf, glb), written by generate.py.
import base64
import json
import os
import random
import struct
import zlib

from corpus_util import put, support, read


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
