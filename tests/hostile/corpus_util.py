# The hostile corpus's shared writer (generate.py and its gen_*.py parts):
# put() writes a file under tests/hostile and lists it in the manifest.
import os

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
