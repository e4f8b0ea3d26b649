// User-defined SDL functions (`#declare f = function(x, y) { x*x + y }`):
// the body compiled to a small expression tree over float parameters, with
// POV-Ray's function-language built-ins, calls to other functions, sum()/
// prod(), and some of functions.inc's internal functions; and splines
// (`spline { cubic_spline 0, <..>, ... }`) evaluated at a float.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "core/base/source_loc.h"
#include "core/math/types.h"

namespace lucent::pov {

struct FunctionDef;

struct FnNode {
  enum class Op {
    Const, Var, Neg, Not, Add, Sub, Mul, Div, Lt, Le, Eq, Ne, Ge, Gt, And, Or, Cond,
    Builtin,  // `index` names the built-in (fn_builtin_names())
    Call,     // another user or internal function
    Sum, Prod  // sum(i, a, b, expr): `index` is i's frame slot; args a, b, expr
  };
  Op op = Op::Const;
  double value = 0.0;
  int index = 0;
  std::vector<FnNode> args;
  std::shared_ptr<const FunctionDef> fn;
};

struct FunctionDef {
  std::vector<std::string> params;  // x, y, z when none are written
  int frame_size = 0;               // params, then sum()/prod() variables
  FnNode body;
  int internal = -1;  // `function { internal(N) }`: one of POV-Ray's built-in functions
  bool opaque = false;  // a pattern/pigment function: parsed, not evaluated
  SourceLoc loc;
};

// The built-ins a function body may call, by index; with their argument
// counts (max -1: any number).
struct FnBuiltin {
  const char* name;
  int min_args, max_args;
};
const std::vector<FnBuiltin>& fn_builtins();
int find_fn_builtin(const std::string& name);  // -1 when not one

// Evaluates `def` at `args` (as many as its parameters; internal functions
// take x, y, z and their extra parameters). Returns false (and leaves `out`)
// when it is an internal function Lucent does not implement.
bool eval_function(const FunctionDef& def, const double* args, size_t n, double& out);

// The internal function's name in functions.inc, for messages ("f_sphere").
std::string internal_function_name(int n);
// The number of arguments internal function n takes (x, y, z and its
// parameters), or -1 when it is not implemented.
int internal_function_arity(int n);

struct SplineDef {
  enum class Kind { Linear, Quadratic, Cubic, Natural };
  Kind kind = Kind::Linear;
  std::vector<double> times;
  std::vector<std::array<double, 5>> points;
  int terms = 3;
};

// The spline's value at t, as POV-Ray's Get_Spline_Val (clamped outside the
// defined range; cubic splines use their first and last points as controls).
std::array<double, 5> eval_spline(const SplineDef& s, double t);

}  // namespace lucent::pov
