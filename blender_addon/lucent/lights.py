"""Blender lights as LucentLight, in Cycles 3.4's units (formulas checked against
Cycles' blender/light.cpp, scene/light.cpp and kernel/light/light.h).

Blender gives every light a colour c and a power (watts) or strength; Cycles
sets strength = c * energy and then:
- POINT, power P [W]: kernel eval_fac = 1 / (4 pi) * invarea with invarea =
  1 / (pi r^2) of the disk of radius r = shadow_soft_size, i.e. radiant
  intensity I = c * P / (4 pi) W/sr whatever the radius (the radius only
  softens shadows). LucentLight: POINT, intensity I, radius r.
- SPOT: the same I = c * P / (4 pi) W/sr inside the cone (a spot does not
  concentrate its power). Cycles' cone: half angle spot_size / 2 and a
  smoothstep edge over cos in [cos_half, cos_half + (1 - cos_half) * blend].
  Inside the cone Cycles also weighs by the cosine to the axis (measured:
  a spot is a point light times cos t times the smoothstep edge).
  LucentLight: SPOT, outer_cone = spot_size / 2, inner_cone =
  acos(cos_half + (1 - cos_half) * spot_blend), spot_falloff 1 (Cycles').
- SUN, strength S [W/m^2]: irradiance c * S on a surface facing it,
  angular diameter `angle`. LucentLight: DIRECTIONAL, intensity c * S.
- AREA, power P: Cycles' area eval_fac = 0.25 * invarea, so the emitted
  radiance is L = c * P / (4 A) W/(m^2 sr), one-sided along the light's -Z,
  with A the area of the light including the object's scale: SQUARE size^2,
  RECTANGLE size * size_y, DISK pi/4 * size^2, ELLIPSE pi/4 * size * size_y
  (sizes times the X and Y scale of the object). LucentLight: RECTANGLE or
  DISK, axis_u = the object's X axis, size = (size_u, size_v) in metres,
  intensity L. (Its total flux pi L A = pi P / 4, as in Cycles.) An area
  spread below 180 degrees is not supported (warning). The camera sees an
  area light only when its object's visible_camera is on (off by default
  for lights in Blender 3.4), as in Cycles.
Directions: a light shines along its object's -Z axis; all vectors go
through the axis change (axes.py).
"""

import math

from . import axes, capi


def _unit(v):
    n = math.sqrt(sum(x * x for x in v)) or 1.0
    return tuple(x / n for x in v), n


def convert(light_obj, matrix, warnings):
    """A LucentLight for a light object with world matrix `matrix`, or None."""
    data = light_obj.data
    out = capi.LucentLight()
    c = tuple(float(x) for x in data.color)
    pos = axes.column(matrix, 3)
    z = axes.column(matrix, 2)
    direction, _ = _unit((-z[0], -z[1], -z[2]))
    out.position[:] = axes.point(pos)
    out.direction[:] = axes.point(direction)
    kind = data.type
    if kind in ("POINT", "SPOT"):
        scale = float(data.energy) / (4.0 * math.pi)
        out.intensity[:] = [x * scale for x in c]
        out.radius = float(data.shadow_soft_size)
        if kind == "POINT":
            out.kind = capi.LIGHT_POINT
        else:
            out.kind = capi.LIGHT_SPOT
            half = float(data.spot_size) * 0.5
            cos_half = math.cos(half)
            cos_inner = min(1.0, cos_half + (1.0 - cos_half) * float(data.spot_blend))
            out.outer_cone = half
            out.inner_cone = math.acos(cos_inner)
            out.spot_falloff = 1
    elif kind == "SUN":
        out.kind = capi.LIGHT_DIRECTIONAL
        out.intensity[:] = [x * float(data.energy) for x in c]
        out.angle = float(data.angle)
    elif kind == "AREA":
        ux, sx = _unit(axes.column(matrix, 0))
        _, sy = _unit(axes.column(matrix, 1))
        shape = data.shape
        size_u = float(data.size) * sx
        size_v = (float(data.size_y) if shape in ("RECTANGLE", "ELLIPSE") else float(data.size)) * sy
        area = size_u * size_v
        if shape in ("DISK", "ELLIPSE"):
            out.kind = capi.LIGHT_DISK
            area *= math.pi / 4.0
        else:
            out.kind = capi.LIGHT_RECTANGLE
        if area <= 0.0:
            warnings.add("Light %s: zero-sized area light skipped" % light_obj.name)
            return None
        radiance = float(data.energy) / (4.0 * area)
        out.intensity[:] = [x * radiance for x in c]
        out.axis_u[:] = axes.point(ux)
        out.camera_invisible = 0 if getattr(light_obj, "visible_camera", True) else 1
        out.size[:] = [size_u, size_v]
        spread = getattr(data, "spread", math.pi)
        if spread < math.pi - 1e-4:
            warnings.add("Light %s: area spread below 180 degrees is not supported" % light_obj.name)
    else:
        warnings.add("Light %s: type %s is not supported" % (light_obj.name, kind))
        return None
    bad = list(dict.fromkeys(name for name, value in _fields(out) if not math.isfinite(value)))
    if bad:
        warnings.add("Light %s: not rendered, its %s %s not finite (NaN or infinite)"
                     % (light_obj.name, ", ".join(bad), "is" if len(bad) == 1 else "are"))
        return None
    return out


_CHECKED = (("intensity", "power"), ("position", "location"), ("direction", "rotation"),
            ("radius", "radius"), ("angle", "angle"), ("outer_cone", "spot size"),
            ("inner_cone", "spot blend"), ("axis_u", "rotation"), ("size", "size"))


def _fields(out):
    """(Blender's name, value) of every float a LucentLight carries."""
    for field, name in _CHECKED:
        v = getattr(out, field)
        for x in (v if hasattr(v, "__len__") else (v,)):
            yield name, float(x)
