"""Blender cameras (and the viewport's view) as LucentCamera, the way Cycles reads them.

Scene camera (blender/camera.cpp in Cycles 3.4):
- position = the camera object's world translation; forward = -Z column and
  up = +Y column of its world matrix (scale ignored), each through the axis
  change (axes.py).
- perspective: focal_length = lens (mm), sensor_width / sensor_height (mm)
  with sensor_fit AUTO / HORIZONTAL / VERTICAL (AUTO: sensor_width spans the
  larger image dimension); yfov is left 0 so the library derives it.
- orthographic: ortho_scale across the fitted dimension (world units).
- panoramic cameras are not supported: rendered as perspective, one warning.
- aspect = (resolution_x * pixel_aspect_x) / (resolution_y * pixel_aspect_y).
- shift_x / shift_y in units of the larger image dimension (Blender's units,
  passed through); clip_start / clip_end in metres.
- depth of field (dof.use_dof): aperture radius = lens / (2 * fstop) mm
  = lens * 1e-3 / (2 * fstop) m (Cycles' aperturesize); focus distance =
  dof.focus_distance, or with dof.focus_object the distance from the camera
  to that object's origin along the camera's forward axis (Cycles'
  blender_camera_focal_distance). Blades and rotation are ignored.

Viewport (region_data): the view matrix is world -> view, so the camera
matrix is its inverse; the window (projection) matrix P gives
perspective when P[3][3] == 0 with yfov = 2 atan(1 / P[1][1]), and shift from
the off-centre terms P[0][2], P[1][2] (NDC offsets: shift = offset / 2 in
units of that dimension, rescaled to the larger one); orthographic: the view
extents 2 / P[0][0] by 2 / P[1][1], ortho_scale the larger of them.
Blender hands over an all-zero matrix for a camera it cannot project
(clip_start == clip_end, ortho_scale 0, a huge shift): from_view raises
LucentError for that or a non-finite one (the viewport prints it and draws
nothing), never ZeroDivisionError. A scene camera the library refuses fails
the final render with an error naming the camera (engine.py).
"""

import math

from . import axes, capi

_FIT = {"AUTO": capi.SENSOR_FIT_AUTO, "HORIZONTAL": capi.SENSOR_FIT_HORIZONTAL,
        "VERTICAL": capi.SENSOR_FIT_VERTICAL}


def image_size(scene):
    """The final render's pixel size (resolution times percentage)."""
    r = scene.render
    w = max(1, int(r.resolution_x * r.resolution_percentage / 100))
    h = max(1, int(r.resolution_y * r.resolution_percentage / 100))
    return w, h


def _place(cam, m):
    """Position, forward and up from a 4x4 camera-to-world matrix (Blender axes)."""
    cam.position[:] = axes.point(axes.column(m, 3))
    fwd = axes.column(m, 2)
    cam.forward[:] = axes.point((-fwd[0], -fwd[1], -fwd[2]))
    cam.up[:] = axes.point(axes.column(m, 1))


def from_camera_object(lib, scene, cam_obj, warnings):
    """A LucentCamera for the scene camera object `cam_obj` (evaluated)."""
    cam = lib.camera()
    r = scene.render
    w, h = image_size(scene)
    cam.aspect = (w * r.pixel_aspect_x) / float(h * r.pixel_aspect_y)
    if cam_obj is None:
        warnings.add("Scene has no camera: rendering from the default camera")
        return cam
    m = cam_obj.matrix_world
    _place(cam, m)
    data = cam_obj.data
    if data.type == "ORTHO":
        cam.kind = capi.CAMERA_ORTHOGRAPHIC
        cam.ortho_scale = data.ortho_scale
    else:
        if data.type == "PANO":
            warnings.add("Camera %s: panoramic cameras are not supported, rendered as perspective"
                         % cam_obj.name)
        cam.kind = capi.CAMERA_PERSPECTIVE
        cam.yfov = 0.0
        cam.focal_length = data.lens
    cam.sensor_width = data.sensor_width
    cam.sensor_height = data.sensor_height
    cam.sensor_fit = _FIT.get(data.sensor_fit, capi.SENSOR_FIT_AUTO)
    cam.shift_x = data.shift_x
    cam.shift_y = data.shift_y
    cam.clip_start = data.clip_start
    cam.clip_end = data.clip_end
    dof = data.dof
    if dof.use_dof and data.type != "ORTHO" and dof.aperture_fstop > 0.0:
        cam.aperture_radius = data.lens * 1e-3 / (2.0 * dof.aperture_fstop)
        cam.focus_distance = max(focus_distance(cam_obj, dof), 1e-4)
    return cam


def focus_distance(cam_obj, dof):
    """Cycles' focal distance: the focus object's depth along the view axis, else the value."""
    target = dof.focus_object
    if target is None:
        return dof.focus_distance
    m = cam_obj.matrix_world
    p = axes.column(m, 3)
    z = axes.column(m, 2)
    t = axes.column(target.matrix_world, 3)
    length = math.sqrt(z[0] ** 2 + z[1] ** 2 + z[2] ** 2) or 1.0
    return abs(sum(-(z[i] / length) * (t[i] - p[i]) for i in range(3)))


def _inverse_rigid(v):
    """The inverse of a rotation + translation 4x4 (a view matrix), as nested lists."""
    r = [[float(v[i][j]) for j in range(3)] for i in range(3)]
    t = [float(v[i][3]) for i in range(3)]
    rt = [[r[j][i] for j in range(3)] for i in range(3)]
    ti = [-sum(rt[i][k] * t[k] for k in range(3)) for i in range(3)]
    return [rt[0] + [ti[0]], rt[1] + [ti[1]], rt[2] + [ti[2]], [0.0, 0.0, 0.0, 1.0]]


def _check_projection(p):
    """Raises LucentError for a window matrix the view cannot be built from:
    Blender gives all zeros for a camera it cannot project (clip_start ==
    clip_end, ortho_scale 0, an enormous shift), and NaN can come through."""
    values = [float(x) for row in p for x in row]
    if not all(math.isfinite(v) for v in values):
        bad = "is not finite"
    elif float(p[0][0]) == 0.0 or float(p[1][1]) == 0.0:
        bad = "is degenerate (check the camera's clipping, scale, lens and shift)"
    else:
        return
    raise capi.LucentError(capi.ERROR_INVALID_ARGUMENT,
                           "the viewport's projection matrix %s; nothing is drawn" % bad)


def from_view(lib, view_matrix, projection, width, height, clip=(0.01, 1000.0)):
    """A LucentCamera for a viewport: view_matrix world->view, projection the window matrix."""
    cam = lib.camera()
    _place(cam, _inverse_rigid(view_matrix))
    w, h = max(1, int(width)), max(1, int(height))
    cam.aspect = w / float(h)
    p = projection
    _check_projection(p)
    larger = float(max(w, h))
    cam.sensor_fit = capi.SENSOR_FIT_AUTO
    if abs(float(p[3][3])) < 1e-6:
        cam.kind = capi.CAMERA_PERSPECTIVE
        cam.yfov = 2.0 * math.atan(1.0 / float(p[1][1]))
        cam.shift_x = float(p[0][2]) / 2.0 * w / larger
        cam.shift_y = float(p[1][2]) / 2.0 * h / larger
    else:
        cam.kind = capi.CAMERA_ORTHOGRAPHIC
        cam.ortho_scale = max(2.0 / float(p[0][0]), 2.0 / float(p[1][1]))
        cam.shift_x = -float(p[0][3]) / 2.0 * w / larger
        cam.shift_y = -float(p[1][3]) / 2.0 * h / larger
    cam.clip_start, cam.clip_end = clip
    return cam
