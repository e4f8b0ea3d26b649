// The plane curves of POV-Ray's prism and lathe: lists of cubic segments
// p(s) = ((a s + b) s + c) s + d, 0 <= s <= 1, built from the control points by
// POV-Ray's rules for linear, quadratic, cubic (Catmull-Rom) and Bezier
// splines, and the crossing-count test that tells whether a point of the
// plane is enclosed by the curve.
#pragma once

#include <vector>

#include "core/desc/shape_desc.h"
#include "core/math/types.h"

namespace lucent {

// SplineKind is in core/desc/shape_desc.h.

struct CubicSegment2 {
  Vec2 a{0.0}, b{0.0}, c{0.0}, d{0.0};
  Vec2 lo{0.0}, hi{0.0};  // bounding rectangle of the segment

  Vec2 at(double s) const { return ((a * s + b) * s + c) * s + d; }
  Vec2 tangent(double s) const { return (3.0 * a * s + 2.0 * b) * s + c; }
};

// One segment from the points of one spline piece; `p` holds the points the
// kind uses (2, 3, 4 or 4). `bezier_reversed` runs a Bezier piece from p[3]
// to p[0], as POV-Ray's prism does (its lathe runs p[0] to p[3]). Fills the
// bounding rectangle.
CubicSegment2 make_segment(SplineKind kind, const Vec2* p, bool bezier_reversed);

// The segments of a prism outline: sub-shapes follow one another in the
// list, each closed by repeating its first point (the second for quadratic
// and cubic splines, whose first point is a control point); Bezier pieces are
// four points each. Throws Error when the points run out inside a segment.
std::vector<CubicSegment2> prism_segments(SplineKind kind, const std::vector<Vec2>& points);

// The segments of a lathe profile: consecutive pieces (one per point after
// the first one, two or three for linear, quadratic, cubic), or groups of four
// points for Bezier. Throws Error when there are too few points.
std::vector<CubicSegment2> lathe_segments(SplineKind kind, const std::vector<Vec2>& points);

// The number of crossings of the half-line from q towards +x with the
// segments, counting crossings at s in [0, 1] with x >= q.x (POV-Ray's
// in_curve); odd means inside.
int count_crossings(const std::vector<CubicSegment2>& segments, const Vec2& q);

// Samples spline segments into continuous polylines, `steps` points per
// segment (a new polyline wherever a segment does not start where the last
// one ended): the outlines that prism and lathe tessellate.
std::vector<std::vector<Vec2>> sample_runs(const std::vector<CubicSegment2>& segs, int steps);

}  // namespace lucent
