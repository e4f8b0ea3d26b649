"""Blender's Z-up world to the ABI's Y-up world (the glTF exporter's axis change).

A Blender point (x, y, z) is the ABI point (x, z, -y): with
C = [[1, 0, 0], [0, 0, 1], [0, -1, 0]] every world-space quantity is
multiplied by C on the left. An object matrix M (object -> Blender world)
becomes C * M (object -> ABI world); mesh data stays in object space. The
inverse, for passes read back (normals): ABI (a, b, c) is Blender (a, -c, b).
Plain Python (no mathutils needed), so it is testable outside Blender.
"""


def point(v):
    """A Blender world point or direction in ABI coordinates (a 3-tuple)."""
    return (float(v[0]), float(v[2]), -float(v[1]))


def to_blender(v):
    """An ABI world vector back in Blender coordinates."""
    return (float(v[0]), -float(v[2]), float(v[1]))


def matrix(m):
    """A Blender 4x4 object->world matrix (rows, e.g. mathutils.Matrix) as the
    ABI's column-major 16 floats of C * M."""
    r0, r1, r2, r3 = m[0], m[1], m[2], m[3]
    # Rows of C * M: row0 = M row0, row1 = M row2, row2 = -M row1, row3 = M row3.
    rows = (r0, r2, (-r1[0], -r1[1], -r1[2], -r1[3]), r3)
    return [float(rows[r][c]) for c in range(4) for r in range(4)]


def column(m, c):
    """Column c (0..3) of a 4x4 Blender matrix, first three entries."""
    return (float(m[0][c]), float(m[1][c]), float(m[2][c]))
