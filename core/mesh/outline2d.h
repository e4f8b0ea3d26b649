// Closed outlines in a plane (loops of 2D points), for the flat caps of
// prisms and the faces of polygons: the even-odd inside test, signed area,
// crossings, and joining holes into their outer loop for ear clipping.
#pragma once

#include <vector>

#include "core/math/types.h"

namespace lucent {

// True when q is inside the loop (crossing count, even-odd).
bool in_loop(const std::vector<Vec2>& loop, const Vec2& q);

// The signed area of the loop: positive when counter-clockwise.
double loop_area(const std::vector<Vec2>& loop);

// True when segments a-b and c-d cross at a point inside both (touching ends
// do not count).
bool segments_cross(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d);

// True when segment a-b crosses an edge of the loop.
bool crosses_any(const Vec2& a, const Vec2& b, const std::vector<Vec2>& loop);

// Joins hole loops (wound against `outer`) into `outer` by a bridge each, from
// the hole's vertex of largest x to the nearest outer vertex it sees, so that
// ear clipping fills the area between them (the bridge's ends are doubled).
std::vector<Vec2> bridge_holes(std::vector<Vec2> outer, std::vector<std::vector<Vec2>> holes);

// The even-odd nesting of a set of loops: depth[i] is how many other loops
// hold loop i's first point (odd: a hole). Each loop is turned to run
// counter-clockwise when it is an outer loop and clockwise when it is a hole,
// as bridge_holes() and the caps' triangulation expect.
std::vector<int> orient_by_nesting(std::vector<std::vector<Vec2>>& loops);

// True when two edges of the loop that are not neighbours cross (loops of
// more than 2,000 points are not checked and report false).
bool self_intersects(const std::vector<Vec2>& loop);

}  // namespace lucent
