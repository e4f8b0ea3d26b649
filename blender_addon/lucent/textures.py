"""Blender images as ABI textures (one upload per image, colour space and channel).

- An image on disk (not packed, source FILE or SEQUENCE... only FILE) goes by
  absolute path to lucent_scene_add_texture_file; the library reads it.
- A packed, generated or otherwise in-memory image goes through
  image.pixels.foreach_get into array('f') and
  lucent_scene_add_texture_pixels (row 0 at the bottom, as Blender stores it).
- `linear` is set for Non-Color / linear colour spaces and float images
  (values as stored otherwise: sRGB-encoded).
- A channel (0..3) may be picked out (for Separate RGB/Color into Metallic
  or Roughness): the image's pixels are read and that one channel uploaded.
A missing file, an image with no file path, one Blender cannot load (no
pixels), one over 65536 pixels a side, or one the library cannot decode
(garbage, truncated, a header promising more than the file holds) is a
warning naming the image, and the slot gets no texture (-1): the render
goes on.
"""

import ctypes
import os
from array import array

import bpy

from . import capi

MAX_SIDE = 65536  # lucent_scene_add_texture_pixels' limit on width and height
_LINEAR_SPACES = ("non-color", "linear", "raw", "xyz", "linear aces", "acescg", "filmic log")


def is_linear(image):
    """True when the image's values are linear data (no sRGB decode)."""
    name = image.colorspace_settings.name.lower()
    if getattr(image.colorspace_settings, "is_data", False):
        return True
    return name in _LINEAR_SPACES or name.startswith("linear")


def image_path(image):
    """The absolute path of an image's file, or None when it lives in memory."""
    if image.packed_file is not None or image.source not in ("FILE", "SEQUENCE", "MOVIE"):
        return None
    return os.path.normpath(bpy.path.abspath(image.filepath_raw or image.filepath,
                                             library=image.library))


class TextureCache:
    """Uploads each (image, channel, linear) once per ABI scene."""

    def __init__(self, lib, scene_handle, warnings):
        self.lib = lib
        self.scene = scene_handle
        self.warnings = warnings
        self.ids = {}

    def texture(self, image, channel=None, linear=None, owner=""):
        """The ABI texture index for `image` (-1 on failure, with a warning)."""
        if image is None:
            return -1
        lin = is_linear(image) if linear is None else bool(linear)
        key = (image.name, channel, lin)
        if key in self.ids:
            return self.ids[key]
        tex = -1
        try:
            tex = self._upload(image, channel, lin)
        except capi.LucentError as e:
            self.warnings.add("%sImage %s could not be used: %s" % (owner, image.name, e.message))
        except (RuntimeError, ValueError, OSError, OverflowError) as e:
            self.warnings.add("%sImage %s could not be read: %s" % (owner, image.name, e))
        except MemoryError:
            self.warnings.add("%sImage %s could not be read: out of memory (rendered without it)"
                              % (owner, image.name))
        self.ids[key] = tex
        return tex

    def _upload(self, image, channel, lin):
        if image.packed_file is None and image.source == "FILE" and not (
                image.filepath_raw or image.filepath):
            self.warnings.add("Image %s has no file path (rendered without it)" % image.name)
            return -1
        path = image_path(image)
        out = ctypes.c_int32(-1)
        if path is not None and channel is None:
            if not os.path.isfile(path):
                self.warnings.add("Image %s: file %s is missing (rendered without it)"
                                  % (image.name, path))
                return -1
            self.lib.check(self.lib.lucent_scene_add_texture_file(
                self.scene, path.encode("utf-8"), 1 if lin else 0, ctypes.byref(out)))
            return out.value
        if path is not None and not os.path.isfile(path):
            self.warnings.add("Image %s: file %s is missing (rendered without it)" % (image.name, path))
            return -1
        w, h = int(image.size[0]), int(image.size[1])
        channels = int(image.channels)
        if w <= 0 or h <= 0 or channels <= 0:
            self.warnings.add("Image %s has no pixels: Blender could not load it (rendered "
                              "without it)" % image.name)
            return -1
        if w > MAX_SIDE or h > MAX_SIDE:
            self.warnings.add("Image %s is %d x %d, larger than the %d x %d Lucent takes "
                              "(rendered without it)" % (image.name, w, h, MAX_SIDE, MAX_SIDE))
            return -1
        px = array("f", bytes(4 * w * h * channels))
        image.pixels.foreach_get(px)
        if channel is not None:
            px = px[min(channel, channels - 1)::channels]
            channels = 1
        if channels > 4:
            px = array("f", (v for i, v in enumerate(px) if i % channels < 4))
            channels = 4
        self.lib.check(self.lib.lucent_scene_add_texture_pixels(
            self.scene, capi.buffer_address(px), w, h, channels, 1 if lin else 0, ctypes.byref(out)))
        return out.value
