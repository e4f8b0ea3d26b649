// The light_source items (including area_light and looks_like), sky_sphere
// and fog statements of the SDL importer, with POV-Ray 3.7's defaults:
// area lights subdivide fully unless `adaptive` lowers the level; a
// looks_like object is moved to the light's position when it is read, then
// follows the light's later transforms, and casts no shadows; fog up
// vectors turn with rotate/scale/matrix (translate is ignored, with a warning).
#include <algorithm>
#include <cmath>

#include "core/base/error.h"
#include "importers/pov/pov_parser.h"

namespace lucent::pov {

bool Parser::try_light_item(LightDesc& l, const Token& t, std::optional<PovObject>& looks_like) {
  if (t.kind != TokenKind::Ident) return false;
  const std::string& k = t.text;
  if (k == "color" || k == "colour" || k == "rgb") {
    unget(t);
    l.color = parse_color().rgb;
  } else if (k == "spotlight") {
    l.kind = LightDesc::Kind::Spot;
  } else if (k == "parallel") {
    l.kind = LightDesc::Kind::Parallel;
  } else if (k == "point_at") {
    l.point_at = parse_vector();
  } else if (k == "radius") {
    l.radius = parse_float();
  } else if (k == "falloff") {
    l.falloff = parse_float();
  } else if (k == "tightness") {
    l.tightness = parse_float();
  } else if (k == "shadowless") {
    l.shadowless = true;
  } else if (k == "fade_distance") {
    l.fade_distance = parse_float();
  } else if (k == "fade_power") {
    l.fade_power = parse_float();
  } else if (k == "area_light") {
    l.area = true;
    l.axis1 = parse_vector();
    accept_sym(",");  // optional, as POV-Ray's Parse_Comma
    l.axis2 = parse_vector();
    accept_sym(",");  // optional, as POV-Ray's Parse_Comma
    // Sizes are checked before they become ints; the grid is allocated whole,
    // so it is capped (a 100000 x 100000 grid ended in std::bad_alloc).
    constexpr double kMaxAreaLights = 1000000;
    auto size = [&](const char* which) {
      Token n = peek();
      double v = parse_float();
      if (!(v >= 1)) fail(n.loc, "area_light size must be greater than zero");
      if (!(v <= kMaxAreaLights))
        fail(n.loc, std::string("area_light ") + which + " size is larger than 1000000");
      return int(v);
    };
    l.size1 = size("first");
    accept_sym(",");  // optional, as POV-Ray's Parse_Comma
    Token n2 = peek();
    l.size2 = size("second");
    if (double(l.size1) * double(l.size2) > kMaxAreaLights)
      fail(n2.loc, "area_light of " + std::to_string(l.size1) + " x " + std::to_string(l.size2) +
                       " lights is larger than 1000000 lights");
  } else if (k == "adaptive") {
    l.adaptive = parse_int();
  } else if (k == "jitter") {
    l.jitter = true;
  } else if (k == "circular") {
    l.circular = true;
  } else if (k == "orient") {
    l.orient = true;
  } else if (k == "area_illumination") {
    l.area_illumination = parse_bool_optional(true);
  } else if (k == "media_interaction" || k == "media_attenuation") {
    parse_bool_optional(true);
  } else if (k == "cylinder") {
    unsupported(t.loc, "cylindrical lights");
  } else if (k == "looks_like") {
    if (looks_like) fail(t.loc, "only one looks_like allowed per light_source");
    expect_sym("{", "after looks_like");
    Token id = next();
    const Value* v = id.kind == TokenKind::Ident ? lookup(id.text) : nullptr;
    PovObject o;
    if (v && v->kind == Value::Kind::Object) o = copy_declared_object(*v->object, id.loc);
    else if (is_object_start(id)) o = parse_object(id);
    else fail(id.loc, "expected an object in looks_like { }, found '" + id.text + "'");
    apply_transform(o, Transform::translate(l.position));
    Token kw = t;
    kw.text = "object";  // the rest of the block: object modifiers
    parse_object_body(o, kw);
    o.desc.flags.no_shadow = true;
    looks_like = std::move(o);
  } else if (k == "projected_through" || k == "photons") {
    unsupported(t.loc, "light_source " + k);
    skip_block_after(t);
  } else {
    return false;
  }
  return true;
}

SkySphereDesc Parser::parse_sky_sphere(const SourceLoc& loc) {
  expect_sym("{", "after sky_sphere");
  SkySphereDesc s;
  if (auto v = take_declared(Value::Kind::SkySphere)) s = *v->sky_sphere;
  s.loc = loc;
  for (;;) {
    Token t = next();
    if (t.sym("}")) break;
    if (t.kind == TokenKind::End) fail(loc, "sky_sphere has no closing '}'");
    Transform step;
    if (try_transform(t, step)) {
      s.transform = s.transform.then(step);
    } else if (t.ident("pigment")) {
      s.pigments.push_back(parse_pigment(PigmentDesc{}));
    } else if (t.ident("emission")) {
      s.emission = parse_color().rgb;
    } else {
      fail(t.loc, "unexpected '" + t.text + "' in sky_sphere");
    }
  }
  if (s.pigments.empty()) fail(loc, "empty sky_sphere statement (it needs a pigment)");
  return s;
}

FogDesc Parser::parse_fog(const SourceLoc& loc) {
  expect_sym("{", "after fog");
  FogDesc f;
  if (auto v = take_declared(Value::Kind::Fog)) f = *v->fog;
  f.loc = loc;
  for (;;) {
    Token t = next();
    if (t.sym("}")) break;
    if (t.kind == TokenKind::End) fail(loc, "fog has no closing '}'");
    if (t.ident("translate")) {
      parse_vector();
      warn(t.loc, "a fog's up vector can't be translated");
      continue;
    }
    Transform step;
    if (try_transform(t, step)) {
      f.up = step.vector(f.up);
      continue;
    }
    const std::string& k = t.text;
    if (k == "color" || k == "colour" || k == "rgb" || k == "rgbf" || k == "rgbt" || k == "rgbft" ||
        k == "srgb" || k == "srgbf" || k == "srgbt" || k == "srgbft") {
      unget(t);
      f.color = parse_color();
    } else if (t.kind == TokenKind::Ident && lookup(k) && lookup(k)->kind == Value::Kind::Color) {
      unget(t);  // a bare colour expression (POV-Ray's CASE_COLOUR)
      f.color = parse_color();
    } else if (k == "distance") {
      f.distance = parse_float();
    } else if (starts_float(t)) {
      unget(t);
      warn(t.loc, "should use the distance keyword in fog");
      f.distance = parse_float();
    } else if (k == "fog_type") {
      Token n = peek();
      f.type = parse_int();
      if (f.type < 1 || f.type > 2) warn(n.loc, "unknown fog type (constant fog used)");
    } else if (k == "fog_alt") {
      f.alt = parse_float();
    } else if (k == "fog_offset") {
      f.offset = parse_float();
    } else if (k == "turb_depth") {
      f.turb_depth = parse_float();
    } else if (k == "up") {
      f.up = parse_vector();
    } else if (k == "turbulence") {
      f.turbulent = true;
      f.turbulence = parse_vector();
    } else if (k == "octaves") {
      f.turbulent = true;
      f.octaves = std::clamp(parse_int(), 1, 10);
    } else if (k == "omega") {
      f.turbulent = true;
      f.omega = parse_float();
    } else if (k == "lambda") {
      f.turbulent = true;
      f.lambda = parse_float();
    } else {
      fail(t.loc, "unexpected '" + k + "' in fog");
    }
  }
  double len = glm::length(f.up);
  if (!(len > 0.0)) fail(loc, "fog: the up vector must not be zero");
  f.up /= len;
  return f;
}

}  // namespace lucent::pov
