#!/usr/bin/python3
# A stand-in for Khronos' DamagedHelmet.glb (which this machine cannot
# download) for measuring memory: a closed ~14.5k-triangle mesh (a dented
# sphere with positions, normals and uvs) and the same five 2048x2048 8-bit
# RGB textures (baseColor, metallicRoughness, normal, occlusion, emissive),
# PNG-encoded inside the GLB with Python's zlib, about 3.7 MB in all like the
# original. Deterministic (fixed seed); numpy only.
"""make_helmet_glb.py OUT.glb [--side 2048]: writes the stand-in DamagedHelmet."""

import argparse
import json
import struct
import zlib

import numpy as np


def png_rgb(img):
    """PNG bytes of an (h, w, 3) uint8 image: filter Up on every row."""
    h, w, _ = img.shape
    rows = img.reshape(h, w * 3).astype(np.int16)
    up = np.empty_like(rows)
    up[0] = rows[0]
    up[1:] = rows[1:] - rows[:-1]
    raw = np.concatenate([np.full((h, 1), 2, np.uint8), (up & 0xFF).astype(np.uint8)], axis=1)

    def chunk(kind, data):
        body = kind + data
        return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body))

    ihdr = struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr) +
            chunk(b"IDAT", zlib.compress(raw.tobytes(), 6)) + chunk(b"IEND", b""))


def textures(side, rng):
    """The five textures: smooth patterns with a little noise (PNG-compressible)."""
    y, x = np.mgrid[0:side, 0:side].astype(np.float32) / side

    def img(*channels, grain=0.075):
        # +-1 on a fraction `grain` of the texels: what sets the PNG's size.
        c = np.stack(channels, axis=-1) * 255.0
        noise = rng.integers(-1, 2, (side, side, 1)) * (rng.random((side, side, 1)) < grain)
        return np.clip(c.astype(np.int16) + noise, 0, 255).astype(np.uint8)

    panels = (np.floor(x * 8) + np.floor(y * 8)) % 2
    base = img(0.4 + 0.3 * np.sin(9 * x), 0.35 + 0.2 * panels, 0.3 + 0.3 * y)
    mr = img(np.zeros_like(x), 0.3 + 0.5 * panels, 0.2 + 0.7 * (1 - panels))
    bump_u = 0.5 + 0.25 * np.sin(40 * np.pi * x) * np.cos(13 * y)
    bump_v = 0.5 + 0.25 * np.cos(40 * np.pi * y)
    normal = img(bump_u, bump_v, 0.9 + 0.1 * x)
    ao = 0.6 + 0.4 * np.cos(3 * (x - 0.5)) * np.cos(3 * (y - 0.5))
    occlusion = img(ao, ao, ao)
    lit = ((np.hypot(x - 0.3, y - 0.6) < 0.05) | (np.abs(y - 0.8) < 0.01)).astype(np.float32)
    emissive = img(lit, 0.8 * lit, 0.3 * lit)
    return [base, mr, normal, occlusion, emissive]


def mesh(rings=86, segments=86):
    """A dented unit sphere: about 2 * rings * segments triangles."""
    v, u = np.mgrid[0:rings + 1, 0:segments + 1].astype(np.float32)
    v /= rings
    u /= segments
    theta, phi = v * np.pi, u * 2 * np.pi
    n = np.stack([np.sin(theta) * np.cos(phi), np.cos(theta), np.sin(theta) * np.sin(phi)], -1)
    r = 1.0 + 0.03 * np.sin(7 * phi) * np.sin(5 * theta)
    pos = (n * r[..., None]).reshape(-1, 3).astype(np.float32)
    nrm = n.reshape(-1, 3).astype(np.float32)
    uv = np.stack([u, v], -1).reshape(-1, 2).astype(np.float32)
    idx = []
    w = segments + 1
    for i in range(rings):
        for j in range(segments):
            a, b, c, d = i * w + j, i * w + j + 1, (i + 1) * w + j, (i + 1) * w + j + 1
            if i > 0:
                idx += [a, c, b]
            if i < rings - 1:
                idx += [b, c, d]
    return pos, nrm, uv, np.array(idx, np.uint32)


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("out")
    ap.add_argument("--side", type=int, default=2048)
    args = ap.parse_args()
    rng = np.random.default_rng(17)
    pos, nrm, uv, idx = mesh()
    blobs, views = [], []

    def add(data, target=None):
        offset = sum(len(b) for b in blobs)
        blobs.append(data + b"\0" * (-len(data) % 4))
        view = {"buffer": 0, "byteOffset": offset, "byteLength": len(data)}
        if target:
            view["target"] = target
        views.append(view)
        return len(views) - 1

    accessors = []
    for arr, kind in ((pos, "VEC3"), (nrm, "VEC3"), (uv, "VEC2")):
        acc = {"bufferView": add(arr.tobytes(), 34962), "componentType": 5126,
               "count": len(arr), "type": kind}
        if arr is pos:
            acc["min"], acc["max"] = pos.min(0).tolist(), pos.max(0).tolist()
        accessors.append(acc)
    accessors.append({"bufferView": add(idx.tobytes(), 34963), "componentType": 5125,
                      "count": len(idx), "type": "SCALAR"})
    images = [{"bufferView": add(png_rgb(t)), "mimeType": "image/png"}
              for t in textures(args.side, rng)]
    doc = {
        "asset": {"version": "2.0", "generator": "lucent reference/memory/make_helmet_glb.py"},
        "scene": 0, "scenes": [{"nodes": [0]}],
        "nodes": [{"mesh": 0, "name": "helmet"}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1, "TEXCOORD_0": 2},
                                    "indices": 3, "material": 0}]}],
        "materials": [{"name": "helmet",
                       "pbrMetallicRoughness": {"baseColorTexture": {"index": 0},
                                                "metallicRoughnessTexture": {"index": 1}},
                       "normalTexture": {"index": 2}, "occlusionTexture": {"index": 3},
                       "emissiveTexture": {"index": 4}, "emissiveFactor": [1, 1, 1]}],
        "samplers": [{"magFilter": 9729, "minFilter": 9987}],
        "textures": [{"sampler": 0, "source": i} for i in range(5)],
        "images": images, "accessors": accessors, "bufferViews": views,
        "buffers": [{"byteLength": sum(len(b) for b in blobs)}],
    }
    js = json.dumps(doc).encode()
    js += b" " * (-len(js) % 4)
    binary = b"".join(blobs)
    total = 12 + 8 + len(js) + 8 + len(binary)
    with open(args.out, "wb") as f:
        f.write(struct.pack("<III", 0x46546C67, 2, total))
        f.write(struct.pack("<II", len(js), 0x4E4F534A) + js)
        f.write(struct.pack("<II", len(binary), 0x004E4942) + binary)
    print(f"{args.out}: {len(idx) // 3} triangles, {len(images)} {args.side}x{args.side} "
          f"RGB textures, {total / 1e6:.2f} MB")


if __name__ == "__main__":
    main()
