// Evaluation of user-defined SDL functions (the expression trees of
// pov_function.h), the internal functions of functions.inc that Lucent
// implements, and spline evaluation with POV-Ray's four interpolations
// (re-derived from the formulas of source/backend/math/splines.cpp).
#include <cmath>

#include "core/materials/noise.h"
#include "importers/pov/pov_function.h"

namespace lucent::pov {

namespace {

bool truthy(double x) { return x != 0.0; }

double eval_node(const FnNode& n, double* frame);

double call_builtin(int index, const std::vector<FnNode>& args, double* frame) {
  const std::string name = fn_builtins()[size_t(index)].name;
  auto a = [&](size_t i) { return eval_node(args[i], frame); };
  if (name == "select") {
    double c = a(0);
    if (args.size() == 3) return c < 0 ? a(1) : a(2);
    return c < 0 ? a(1) : c == 0 ? a(2) : a(3);
  }
  if (name == "min" || name == "max") {
    double r = a(0);
    for (size_t i = 1; i < args.size(); ++i) r = name == "min" ? std::min(r, a(i)) : std::max(r, a(i));
    return r;
  }
  double x = a(0);
  if (name == "abs") return std::fabs(x);
  if (name == "acos") return std::acos(x);
  if (name == "acosh") return std::acosh(x);
  if (name == "asin") return std::asin(x);
  if (name == "asinh") return std::asinh(x);
  if (name == "atan") return std::atan(x);
  if (name == "atanh") return std::atanh(x);
  if (name == "ceil") return std::ceil(x);
  if (name == "cos") return std::cos(x);
  if (name == "cosh") return std::cosh(x);
  if (name == "degrees") return x * 180.0 / M_PI;
  if (name == "exp") return std::exp(x);
  if (name == "floor") return std::floor(x);
  if (name == "int") return std::trunc(x);
  if (name == "ln") return std::log(x);
  if (name == "log") return std::log10(x);
  if (name == "radians") return x * M_PI / 180.0;
  if (name == "sin") return std::sin(x);
  if (name == "sinh") return std::sinh(x);
  if (name == "sqrt") return std::sqrt(x);
  if (name == "tan") return std::tan(x);
  if (name == "tanh") return std::tanh(x);
  double y = a(1);
  if (name == "atan2") return std::atan2(x, y);
  if (name == "pow") return std::pow(x, y);
  if (name == "mod") return std::fmod(x, y);
  if (name == "div") return std::trunc(x / y);
  return 0.0;
}

double eval_node(const FnNode& n, double* frame) {
  using Op = FnNode::Op;
  auto a = [&](size_t i) { return eval_node(n.args[i], frame); };
  switch (n.op) {
    case Op::Const: return n.value;
    case Op::Var: return frame[n.index];
    case Op::Neg: return -a(0);
    case Op::Not: return truthy(a(0)) ? 0.0 : 1.0;
    case Op::Add: return a(0) + a(1);
    case Op::Sub: return a(0) - a(1);
    case Op::Mul: return a(0) * a(1);
    case Op::Div: return a(0) / a(1);
    case Op::Lt: return a(0) < a(1) ? 1.0 : 0.0;
    case Op::Le: return a(0) <= a(1) ? 1.0 : 0.0;
    case Op::Eq: return a(0) == a(1) ? 1.0 : 0.0;
    case Op::Ne: return a(0) != a(1) ? 1.0 : 0.0;
    case Op::Ge: return a(0) >= a(1) ? 1.0 : 0.0;
    case Op::Gt: return a(0) > a(1) ? 1.0 : 0.0;
    case Op::And: return truthy(a(0)) && truthy(a(1)) ? 1.0 : 0.0;
    case Op::Or: return truthy(a(0)) || truthy(a(1)) ? 1.0 : 0.0;
    case Op::Cond: return truthy(a(0)) ? a(1) : a(2);
    case Op::Builtin: return call_builtin(n.index, n.args, frame);
    case Op::Call: {
      std::vector<double> args(n.args.size());
      for (size_t i = 0; i < args.size(); ++i) args[i] = a(i);
      double out = 0.0;
      eval_function(*n.fn, args.data(), args.size(), out);
      return out;
    }
    case Op::Sum:
    case Op::Prod: {
      double lo = a(0), hi = a(1);
      double r = n.op == Op::Sum ? 0.0 : 1.0;
      long guard = 0;
      for (double i = lo; i <= hi && guard < 100000000; i += 1.0, ++guard) {
        frame[n.index] = i;
        double v = a(2);
        r = n.op == Op::Sum ? r + v : r * v;
      }
      return r;
    }
  }
  return 0.0;
}

// The internal functions of functions.inc Lucent implements: number, name,
// argument count (x, y, z and the parameters).
struct Internal {
  int number;
  const char* name;
  int arity;
};
const Internal kInternals[] = {{17, "f_ellipsoid", 6}, {47, "f_ph", 3},      {57, "f_r", 3},
                               {60, "f_rounded_box", 7}, {61, "f_sphere", 4}, {69, "f_th", 3},
                               {70, "f_torus", 5},     {76, "f_noise3d", 3}};

double eval_internal(int number, const double* p) {
  double x = p[0], y = p[1], z = p[2];
  switch (number) {
    case 17: return std::sqrt(x * x * p[3] * p[3] + y * y * p[4] * p[4] + z * z * p[5] * p[5]);
    case 47: return std::atan2(std::sqrt(x * x + z * z), y);
    case 57: return std::sqrt(x * x + y * y + z * z);
    case 60: {
      // Distance outside a box of half-size p[4..6] with edges rounded by p[3].
      double r = p[3];
      Vec3 q(x, y, z), half(p[4], p[5], p[6]);
      Vec3 d(0.0);
      for (int i = 0; i < 3; ++i) {
        double inner = half[i] - r;
        double v = q[i];
        d[i] = std::max(v > -inner ? 0.0 : -inner - v, v < inner ? 0.0 : v - inner);
      }
      return -r + std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z) - 1e-6;
    }
    case 61: return -p[3] + std::sqrt(x * x + y * y + z * z);
    case 69: return std::atan2(x, z);
    case 70: {
      double xr = std::sqrt(x * x + z * z) - p[3];
      return -p[4] + std::sqrt(xr * xr + y * y);
    }
    case 76: return noise(Vec3(x, y, z), 2);
  }
  return 0.0;
}

}  // namespace

const std::vector<FnBuiltin>& fn_builtins() {
  static const std::vector<FnBuiltin> b = {
      {"abs", 1, 1},   {"acos", 1, 1},  {"acosh", 1, 1}, {"asin", 1, 1},    {"asinh", 1, 1},
      {"atan", 1, 1},  {"atanh", 1, 1}, {"ceil", 1, 1},  {"cos", 1, 1},     {"cosh", 1, 1},
      {"degrees", 1, 1}, {"exp", 1, 1}, {"floor", 1, 1}, {"int", 1, 1},     {"ln", 1, 1},
      {"log", 1, 1},   {"radians", 1, 1}, {"sin", 1, 1}, {"sinh", 1, 1},    {"sqrt", 1, 1},
      {"tan", 1, 1},   {"tanh", 1, 1},  {"atan2", 2, 2}, {"pow", 2, 2},     {"mod", 2, 2},
      {"div", 2, 2},   {"select", 3, 4}, {"min", 1, -1}, {"max", 1, -1}};
  return b;
}

int find_fn_builtin(const std::string& name) {
  const auto& b = fn_builtins();
  for (size_t i = 0; i < b.size(); ++i)
    if (name == b[i].name) return int(i);
  return -1;
}

std::string internal_function_name(int n) {
  for (const Internal& i : kInternals)
    if (i.number == n) return i.name;
  return "internal(" + std::to_string(n) + ")";
}

int internal_function_arity(int n) {
  for (const Internal& i : kInternals)
    if (i.number == n) return i.arity;
  return -1;
}

bool eval_function(const FunctionDef& def, const double* args, size_t n, double& out) {
  if (def.opaque) return false;
  if (def.internal >= 0) {
    int arity = internal_function_arity(def.internal);
    if (arity < 0) return false;
    double p[8] = {0, 0, 0, 0, 0, 0, 0, 0};
    for (size_t i = 0; i < n && i < 8; ++i) p[i] = args[i];
    out = eval_internal(def.internal, p);
    return true;
  }
  std::vector<double> frame(size_t(std::max(def.frame_size, 1)), 0.0);
  for (size_t i = 0; i < n && i < frame.size(); ++i) frame[i] = args[i];
  out = eval_node(def.body, frame.data());
  return true;
}

std::array<double, 5> eval_spline(const SplineDef& s, double p) {
  const auto& t = s.times;
  const auto& v = s.points;
  std::array<double, 5> out{};
  if (t.empty()) return out;
  int last = int(t.size()) - 1;
  if (last == 0) return v[0];
  // i: the point at the end of p's segment (0 before the first, last+1 after the last).
  int i;
  if (p <= t[0]) i = 0;
  else if (p >= t[size_t(last)]) i = last + 1;
  else {
    i = 1;
    while (t[size_t(i)] < p) ++i;
  }
  auto P = [&](int j) { return t[size_t(j)]; };
  auto V = [&](int j, int k) { return v[size_t(j)][size_t(k)]; };
  for (int k = 0; k < 5; ++k) {
    double r;
    if (s.kind == SplineDef::Kind::Cubic) {
      if (last == 1) {
        r = (V(0, k) + V(1, k)) / 2.0;
      } else if (i < 2) {
        r = V(1, k);
      } else if (i >= last) {
        r = V(last - 1, k);
      } else {
        // Catmull-Rom between points i-1 and i, tangents from the neighbours.
        int j = i - 1;
        double dt = P(j + 1) - P(j);
        double u = (p - P(j)) / dt;
        double s0 = (V(j, k) - V(j - 1, k)) / (P(j) - P(j - 1));
        double s1 = (V(j + 1, k) - V(j, k)) / dt;
        double s2 = (V(j + 2, k) - V(j + 1, k)) / (P(j + 2) - P(j + 1));
        double d0 = (s0 + s1) / 2.0 * dt, d1 = (s2 + s1) / 2.0 * dt;
        double u2 = u * u, u3 = u2 * u;
        r = V(j, k) * (2 * u3 - 3 * u2 + 1) + V(j + 1, k) * (3 * u2 - 2 * u3) + d0 * (u3 - 2 * u2 + u) +
            d1 * (u3 - u2);
      }
    } else if (i == 0) {
      r = V(0, k);
    } else if (i > last) {
      r = V(last, k);
    } else if (s.kind == SplineDef::Kind::Linear || (s.kind == SplineDef::Kind::Quadratic && last == 1)) {
      int j = i - 1;
      r = (p - P(j)) * (V(j + 1, k) - V(j, k)) / (P(j + 1) - P(j)) + V(j, k);
    } else if (s.kind == SplineDef::Kind::Quadratic) {
      // The parabola through three points: (i-2, i-1, i), or (0, 1, 2) in the first segment.
      int m = i > 1 ? i - 1 : i;
      double p1 = P(m - 1), p2 = P(m), p3 = P(m + 1);
      double v1 = V(m - 1, k), v2 = V(m, k), v3 = V(m + 1, k);
      double l1 = (p - p2) * (p - p3) / ((p1 - p2) * (p1 - p3));
      double l2 = (p - p1) * (p - p3) / ((p2 - p1) * (p2 - p3));
      double l3 = (p - p1) * (p - p2) / ((p3 - p1) * (p3 - p2));
      r = v1 * l1 + v2 * l2 + v3 * l3;
    } else {
      // Natural cubic: second derivatives c (zero at both ends) from the
      // tridiagonal system, then the cubic of segment i-1.
      size_t n = t.size();
      std::vector<double> h(n), b(n), u(n), w(n), c(n, 0.0);
      for (size_t a = 0; a + 1 < n; ++a) {
        h[a] = t[a + 1] - t[a];
        b[a] = (v[a + 1][size_t(k)] - v[a][size_t(k)]) / h[a];
      }
      if (n > 2) {
        u[1] = 2 * (h[0] + h[1]);
        w[1] = 6 * (b[1] - b[0]);
        for (size_t a = 2; a + 1 < n; ++a) {
          u[a] = 2 * (h[a] + h[a - 1]) - h[a - 1] * h[a - 1] / u[a - 1];
          w[a] = 6 * (b[a] - b[a - 1]) - h[a - 1] * w[a - 1] / u[a - 1];
        }
        for (size_t a = n - 2; a > 0; --a) c[a] = (w[a] - h[a] * c[a + 1]) / u[a];
      }
      size_t j = size_t(i - 1);
      double hj = h[j], dp = p - t[j];
      double tmp = c[j] / 2.0 + dp * (c[j + 1] - c[j]) / (6.0 * hj);
      tmp = -(hj / 6.0) * (c[j + 1] + 2.0 * c[j]) + (v[j + 1][size_t(k)] - v[j][size_t(k)]) / hj + dp * tmp;
      r = v[j][size_t(k)] + dp * tmp;
    }
    out[size_t(k)] = r;
  }
  return out;
}

}  // namespace lucent::pov
