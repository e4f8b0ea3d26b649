// SDL bodies of the curved and flat shapes beyond the quadrics: polygon,
// prism, lathe, sor, superellipsoid, blob and height_field (from an image
// file), with POV-Ray 3.7's parser
// checks (point counts, closing sub-polygons and outlines), and the object
// lists of clipped_by and bounded_by.
#include <cmath>

#include "core/base/error.h"
#include "core/image/height_map.h"
#include "importers/pov/pov_parser.h"

namespace lucent::pov {

namespace {

constexpr double kEpsilon = 1e-10;  // POV-Ray's EPSILON

bool near2(const Vec2& a, const Vec2& b) {
  return std::abs(a.x - b.x) < kEpsilon && std::abs(a.y - b.y) < kEpsilon;
}

// The spline keywords shared by prism and lathe.
bool spline_keyword(const Token& t, SplineKind& kind) {
  if (t.ident("linear_spline"))
    kind = SplineKind::Linear;
  else if (t.ident("quadratic_spline"))
    kind = SplineKind::Quadratic;
  else if (t.ident("cubic_spline"))
    kind = SplineKind::Cubic;
  else if (t.ident("bezier_spline"))
    kind = SplineKind::Bezier;
  else
    return false;
  return true;
}

}  // namespace

void Parser::parse_polygon_body(PovObject& o) {
  Token at = peek();
  double count = parse_float();
  if (!(count >= 3.0) || count > 1e7) fail(at.loc, "polygon needs at least three points");
  std::vector<Vec3> pts;
  for (long i = 0; i < long(count); ++i) {
    accept_sym(",");
    pts.push_back(parse_vector());
  }
  // Sub-polygons: a point equal to the current first point closes one (made
  // an exact copy) and the next point starts another.
  Vec3 first = pts[0];
  bool closed = false;
  for (size_t i = 1; i < pts.size(); ++i) {
    closed = false;
    Vec3 d = glm::abs(pts[i] - first);
    if (d.x < kEpsilon && d.y < kEpsilon && d.z < kEpsilon) {
      pts[i] = first;
      ++i;
      if (i < pts.size()) first = pts[i];
      closed = true;
    }
  }
  if (!closed) {
    warn(o.desc.loc, "polygon not closed; closing it");
    pts.push_back(first);
  }
  o.desc.shape = PolygonDesc{std::move(pts)};
}

void Parser::parse_prism_body(PovObject& o) {
  PrismDesc p;
  for (;;) {
    Token t = next();
    if (spline_keyword(t, p.spline)) continue;
    if (t.ident("linear_sweep"))
      p.conic = false;
    else if (t.ident("conic_sweep"))
      p.conic = true;
    else {
      unget(t);
      break;
    }
  }
  p.height1 = parse_float();
  accept_sym(",");
  p.height2 = parse_float();
  accept_sym(",");
  if (p.height1 > p.height2) std::swap(p.height1, p.height2);
  Token at = peek();
  double count = parse_float();
  long n = count > 0 && count < 1e7 ? long(count) : 0;
  switch (p.spline) {
    case SplineKind::Linear:
      if (n < 3) fail(at.loc, "prism with linear splines must have at least three points");
      break;
    case SplineKind::Quadratic:
      if (n < 5) fail(at.loc, "prism with quadratic splines must have at least five points");
      break;
    case SplineKind::Cubic:
      if (n < 6) fail(at.loc, "prism with cubic splines must have at least six points");
      break;
    case SplineKind::Bezier:
      if (n < 4 || n % 4 != 0)
        fail(at.loc, "prism with Bezier splines must have four points per segment");
      break;
  }
  for (long i = 0; i < n; ++i) {
    accept_sym(",");
    Vec3 v = parse_vector();
    p.points.push_back({v.x, v.y});
  }
  if (accept_ident("open")) p.open = true;
  // Closing, as POV-Ray's parser checks it.
  std::vector<Vec2>& pts = p.points;
  bool closed = false;
  if (p.spline != SplineKind::Bezier) {
    size_t i = p.spline == SplineKind::Linear ? 1 : 2;
    Vec2 first = p.spline == SplineKind::Linear ? pts[0] : pts[1];
    size_t skip = p.spline == SplineKind::Linear ? 1 : p.spline == SplineKind::Quadratic ? 2 : 3;
    for (; i < pts.size(); ++i) {
      closed = false;
      if (near2(first, pts[i])) {
        i += skip;
        if (i < pts.size()) first = pts[i];
        closed = true;
      }
    }
    if (!closed && p.spline == SplineKind::Linear) {
      warn(o.desc.loc, "linear prism not closed; closing it");
      pts.push_back(first);
      closed = true;
    }
  } else {
    closed = true;
    size_t loop = 0;
    for (size_t i = 4; i < pts.size(); i += 4) {
      if (!near2(pts[i], pts[i - 1])) {
        if (!near2(pts[i - 1], pts[loop])) {
          closed = false;
          break;
        }
        loop = i;
      }
    }
    if (!near2(pts.back(), pts[loop])) closed = false;
  }
  o.desc.shape = p;
  if (!closed) {
    warn(o.desc.loc, "prism not closed; left out (as POV-Ray ignores it)");
    o.skipped = true;
  }
}

void Parser::parse_lathe_body(PovObject& o) {
  LatheDesc l;
  while (spline_keyword(peek(), l.spline)) next();
  Token at = peek();
  double count = parse_float();
  long n = count > 0 && count < 1e7 ? long(count) : 0;
  switch (l.spline) {
    case SplineKind::Linear:
      if (n < 2) fail(at.loc, "lathe with linear splines must have at least two points");
      break;
    case SplineKind::Quadratic:
      if (n < 3) fail(at.loc, "lathe with quadratic splines must have at least three points");
      break;
    case SplineKind::Cubic:
      if (n < 4) fail(at.loc, "lathe with cubic splines must have at least four points");
      break;
    case SplineKind::Bezier:
      if (n < 4 || n % 4 != 0)
        fail(at.loc, "lathe with Bezier splines must have four points per segment");
      break;
  }
  for (long i = 0; i < n; ++i) {
    accept_sym(",");
    Token pt = peek();
    Vec3 v = parse_vector();
    if (i > 0 && i < n - 1 && v.x < 0.0) fail(pt.loc, "incorrect point in lathe (negative radius)");
    l.points.push_back({v.x, v.y});
  }
  o.desc.shape = l;
}

void Parser::parse_sor_body(PovObject& o) {
  SorDesc s;
  Token at = peek();
  double count = parse_float();
  long n = count > 0 && count < 1e7 ? long(count) : 0;
  if (n < 4) fail(at.loc, "surface of revolution must have at least four points");
  for (long i = 0; i < n; ++i) {
    accept_sym(",");
    Token pt = peek();
    Vec3 v = parse_vector();
    if (v.x < 0.0 || (i > 1 && i < n - 1 && v.y <= s.points.back().y))
      fail(pt.loc,
           "incorrect point in surface of revolution (negative radius or height not increasing)");
    s.points.push_back({v.x, v.y});
  }
  if (accept_ident("open")) s.open = true;
  for (size_t i = 0; i + 3 < s.points.size(); ++i) {
    if (std::abs(s.points[i + 2].y - s.points[i].y) < kEpsilon ||
        std::abs(s.points[i + 3].y - s.points[i + 1].y) < kEpsilon)
      fail(at.loc, "incorrect point in surface of revolution (equal heights)");
  }
  o.desc.shape = s;
}

void Parser::parse_superellipsoid_body(PovObject& o) {
  Vec3 v = parse_vector();
  SuperellipsoidDesc s;
  s.e = v.x;
  s.n = v.y;
  o.desc.shape = s;
}

void Parser::parse_blob_body(PovObject& o) {
  BlobDesc b;
  for (;;) {
    Token t = next();
    if (t.ident("threshold")) {
      b.threshold = parse_float();
    } else if (t.ident("sphere") || t.ident("cylinder")) {
      BlobComponentDesc c;
      c.cylinder = t.text == "cylinder";
      expect_sym("{", ("after " + t.text + " in blob").c_str());
      c.a = parse_vector();
      accept_sym(",");
      if (c.cylinder) {
        c.b = parse_vector();
        accept_sym(",");
      }
      c.radius = parse_float();
      accept_sym(",");
      accept_ident("strength");
      c.strength = parse_float();
      // Component modifiers: transforms move the component (rigid motions and
      // uniform scales only); textures stay unsupported.
      for (;;) {
        Token m = next();
        if (m.sym("}")) break;
        if (m.kind == TokenKind::End) fail(t.loc, "blob component has no closing '}'");
        Transform step;
        if (try_transform(m, step)) {
          Vec3 x = step.vector(Vec3(1, 0, 0)), y = step.vector(Vec3(0, 1, 0)),
               z = step.vector(Vec3(0, 0, 1));
          double s = glm::length(x);
          if (std::abs(glm::length(y) - s) > 1e-9 * s || std::abs(glm::length(z) - s) > 1e-9 * s ||
              std::abs(glm::dot(x, y)) > 1e-9 * s * s || std::abs(glm::dot(x, z)) > 1e-9 * s * s)
            unsupported(m.loc, "non-uniform transforms of blob components");
          c.a = step.point(c.a);
          c.b = step.point(c.b);
          c.radius *= s;
          continue;
        }
        if (m.ident("texture") || m.ident("pigment") || m.ident("finish") || m.ident("normal")) {
          unsupported(m.loc, "textures of blob components");
          skip_block_after(m);
          continue;
        }
        fail(m.loc, "unexpected '" + m.text + "' in a blob component");
      }
      b.components.push_back(c);
    } else if (t.ident("component")) {
      BlobComponentDesc c;
      c.strength = parse_float();
      accept_sym(",");
      c.radius = parse_float();
      accept_sym(",");
      c.a = parse_vector();
      b.components.push_back(c);
    } else if (t.ident("sturm") || t.ident("hierarchy")) {
      parse_bool_optional(true);
    } else {
      unget(t);
      break;
    }
  }
  if (b.components.empty()) {
    warn(o.desc.loc, "blob has no components; left out");
    o.skipped = true;
  }
  o.desc.shape = b;
}

void Parser::parse_height_field_body(PovObject& o) {
  static const char* const kTypes[] = {"png",  "tga", "pgm", "ppm", "gif", "jpeg",
                                       "tiff", "exr", "hdr", "iff", "pot", "sys"};
  Token t = peek();
  for (const char* k : kTypes)
    if (t.ident(k)) {
      next();
      if (t.text == "gif" || t.text == "pot" || t.text == "iff" || t.text == "sys")
        unsupported(t.loc, "height_field image type '" + t.text + "'");
      break;
    }
  Token at = peek();
  if (at.ident("function")) fail(at.loc, "height_field from a function is not supported");
  Value name = parse_expression();
  if (name.kind != Value::Kind::String) fail(at.loc, "expected the height_field's image file name");
  std::string path;
  try {
    path = resolve_include(name.str, at.loc);
  } catch (const Error&) {
    fail(at.loc, "cannot find the height_field image '" + name.str + "'");
  }
  HeightMap map;
  try {
    map = read_height_map(path);
  } catch (const Error& e) {
    fail(at.loc, e.what());
  }
  HeightFieldDesc hf;
  hf.width = map.width;
  hf.depth = map.height;
  hf.heights = std::move(map.values);
  for (;;) {
    Token k = next();
    if (k.ident("smooth"))
      hf.smooth = true;
    else if (k.ident("water_level"))
      hf.water_level = parse_float();
    else if (k.ident("hierarchy"))
      parse_bool_optional(true);
    else {
      unget(k);
      break;
    }
  }
  o.desc.shape = std::move(hf);
}

void Parser::parse_clip_or_bound(PovObject& o, const Token& kw) {
  const bool clip = kw.text == "clipped_by";
  expect_sym("{", ("after " + kw.text).c_str());
  std::vector<PovObject>& list = clip ? o.clip : o.bound;
  for (;;) {
    Token t = next();
    if (t.sym("}")) return;
    if (t.kind == TokenKind::End) fail(kw.loc, kw.text + " has no closing '}'");
    if (clip && t.ident("bounded_by")) {
      // clipped_by { bounded_by }: clip by the bounding objects given so far.
      for (const PovObject& b : o.bound) o.clip.push_back(b);
      continue;
    }
    if (!clip && t.ident("clipped_by")) {
      for (const PovObject& c : o.clip) o.bound.push_back(c);
      continue;
    }
    if (!is_object_start(t))
      fail(t.loc, "expected an object in " + kw.text + ", found '" + t.text + "'");
    PovObject child = parse_object(t);
    if (child.skipped) continue;
    list.push_back(std::move(child));
  }
}

}  // namespace lucent::pov
