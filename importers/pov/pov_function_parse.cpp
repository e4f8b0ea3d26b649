// Parsing of user-defined functions (`function(x, y) { x*x + y }`, `function {
// internal(61) }`, pattern functions kept opaque), their calls from float
// expressions, and splines (`spline { cubic_spline 0, <..> ... }`, `S(t)`).
// Function bodies are compiled once into the trees of pov_function.h;
// declared floats and vectors they mention are read at declaration time, as
// POV-Ray does.
#include "core/base/error.h"
#include "importers/pov/pov_parser.h"

namespace lucent::pov {

namespace {

FnNode node(FnNode::Op op, std::vector<FnNode> args = {}) {
  FnNode n;
  n.op = op;
  n.args = std::move(args);
  return n;
}

FnNode constant(double v) {
  FnNode n;
  n.value = v;
  return n;
}

int find_var(const Parser::FnScope& sc, const std::string& name) {
  for (size_t i = sc.vars.size(); i-- > 0;)
    if (sc.vars[i] == name) return int(i);
  return -1;
}

}  // namespace

Value Parser::parse_function_decl(const Token& kw) {
  auto def = std::make_shared<FunctionDef>();
  def->loc = kw.loc;
  if (accept_sym("(")) {
    if (!accept_sym(")")) {
      do {
        Token p = next();
        if (p.kind != TokenKind::Ident) fail(p.loc, "expected a parameter name in function( )");
        for (const std::string& q : def->params)
          if (q == p.text) fail(p.loc, "function parameter '" + p.text + "' given twice");
        def->params.push_back(p.text);
      } while (accept_sym(","));
      expect_sym(")", "after the function parameters");
    }
  } else {
    def->params = {"x", "y", "z"};
  }
  Token open = next();
  if (open.kind == TokenKind::Ident) {
    // `function Name { ... }` forms (pigment/pattern functions) are opaque.
    open = next();
    def->opaque = true;
  }
  if (!open.sym("{")) fail(open.loc, "expected '{' after function");
  Token first = peek();
  if (def->opaque || first.ident("pattern") || first.ident("pigment") || first.ident("spline")) {
    // Declaring one is harmless (functions.inc does); calling it warns.
    def->opaque = true;
    skip_braced();
  } else if (first.ident("internal")) {
    next();
    expect_sym("(", "after internal");
    def->internal = parse_int();
    expect_sym(")", "after internal(N");
    expect_sym("}", "after internal(N)");
  } else {
    FnScope sc;
    sc.vars = def->params;
    sc.frame_size = int(sc.vars.size());
    def->body = parse_fn_expr(sc);
    def->frame_size = sc.frame_size;
    expect_sym("}", "at the end of the function body");
  }
  Value v;
  v.kind = Value::Kind::Function;
  v.function = def;
  return v;
}

FnNode Parser::parse_fn_expr(FnScope& sc) {
  Token at = peek();
  NestingGuard guard(*this, at.loc);
  FnNode c = parse_fn_or(sc);
  if (!peek_raw().sym("?")) return c;
  next();
  FnNode a = parse_fn_expr(sc);
  expect_sym(":", "in a ?: expression");
  FnNode b = parse_fn_expr(sc);
  return node(FnNode::Op::Cond, {std::move(c), std::move(a), std::move(b)});
}

FnNode Parser::parse_fn_or(FnScope& sc) {
  FnNode l = parse_fn_and(sc);
  while (peek_raw().sym("|")) {
    next();
    l = node(FnNode::Op::Or, {std::move(l), parse_fn_and(sc)});
  }
  return l;
}

FnNode Parser::parse_fn_and(FnScope& sc) {
  FnNode l = parse_fn_relation(sc);
  while (peek_raw().sym("&")) {
    next();
    l = node(FnNode::Op::And, {std::move(l), parse_fn_relation(sc)});
  }
  return l;
}

FnNode Parser::parse_fn_relation(FnScope& sc) {
  FnNode l = parse_fn_sum(sc);
  for (;;) {
    Token op = peek_raw();
    using Op = FnNode::Op;
    Op o;
    if (op.sym("<")) o = Op::Lt;
    else if (op.sym("<=")) o = Op::Le;
    else if (op.sym("=")) o = Op::Eq;
    else if (op.sym("!=")) o = Op::Ne;
    else if (op.sym(">=")) o = Op::Ge;
    else if (op.sym(">")) o = Op::Gt;
    else return l;
    next();
    l = node(o, {std::move(l), parse_fn_sum(sc)});
  }
}

FnNode Parser::parse_fn_sum(FnScope& sc) {
  FnNode l = parse_fn_product(sc);
  for (;;) {
    Token op = peek_raw();
    if (!op.sym("+") && !op.sym("-")) return l;
    next();
    l = node(op.text == "+" ? FnNode::Op::Add : FnNode::Op::Sub, {std::move(l), parse_fn_product(sc)});
  }
}

FnNode Parser::parse_fn_product(FnScope& sc) {
  FnNode l = parse_fn_unary(sc);
  for (;;) {
    Token op = peek_raw();
    if (!op.sym("*") && !op.sym("/")) return l;
    next();
    l = node(op.text == "*" ? FnNode::Op::Mul : FnNode::Op::Div, {std::move(l), parse_fn_unary(sc)});
  }
}

FnNode Parser::parse_fn_unary(FnScope& sc) {
  Token t = next();
  if (t.sym("-") || t.sym("+") || t.sym("!")) {
    NestingGuard guard(*this, t.loc);
    FnNode v = parse_fn_unary(sc);
    if (t.text == "+") return v;
    return node(t.text == "-" ? FnNode::Op::Neg : FnNode::Op::Not, {std::move(v)});
  }
  unget(t);
  return parse_fn_primary(sc);
}

FnNode Parser::parse_fn_primary(FnScope& sc) {
  Token t = next();
  NestingGuard guard(*this, t.loc);
  if (t.kind == TokenKind::Number) return constant(t.number);
  if (t.sym("(")) {
    FnNode v = parse_fn_expr(sc);
    expect_sym(")", "to close '('");
    return v;
  }
  if (t.kind != TokenKind::Ident)
    fail(t.loc, "expected a float expression in the function body, found '" + t.text + "'");
  int var = find_var(sc, t.text);
  if (var >= 0) {
    FnNode n = node(FnNode::Op::Var);
    n.index = var;
    return n;
  }
  auto args = [&](const std::string& what) {
    std::vector<FnNode> a;
    expect_sym("(", ("after " + what).c_str());
    if (!accept_sym(")")) {
      do a.push_back(parse_fn_expr(sc));
      while (accept_sym(","));
      expect_sym(")", ("after the arguments of " + what).c_str());
    }
    return a;
  };
  if (t.ident("sum") || t.ident("prod")) {
    expect_sym("(", ("after " + t.text).c_str());
    Token v = next();
    if (v.kind != TokenKind::Ident) fail(v.loc, "expected the " + t.text + "() variable");
    expect_sym(",", ("after the " + t.text + "() variable").c_str());
    FnNode lo = parse_fn_expr(sc);
    expect_sym(",", ("in " + t.text + "()").c_str());
    FnNode hi = parse_fn_expr(sc);
    expect_sym(",", ("in " + t.text + "()").c_str());
    sc.vars.push_back(v.text);
    int slot = int(sc.vars.size()) - 1;
    sc.frame_size = std::max(sc.frame_size, slot + 1);
    FnNode body = parse_fn_expr(sc);
    sc.vars.pop_back();
    expect_sym(")", ("after " + t.text + "()").c_str());
    FnNode n = node(t.ident("sum") ? FnNode::Op::Sum : FnNode::Op::Prod, {std::move(lo), std::move(hi), std::move(body)});
    n.index = slot;
    return n;
  }
  int b = find_fn_builtin(t.text);
  if (b >= 0 && peek_raw().sym("(")) {
    FnNode n = node(FnNode::Op::Builtin, args(t.text));
    n.index = b;
    const FnBuiltin& fb = fn_builtins()[size_t(b)];
    int count = int(n.args.size());
    if (count < fb.min_args || (fb.max_args >= 0 && count > fb.max_args))
      fail(t.loc, t.text + "() takes " + std::to_string(fb.min_args) +
                      (fb.max_args == fb.min_args ? "" : fb.max_args < 0 ? " or more" : " to " + std::to_string(fb.max_args)) +
                      " arguments, given " + std::to_string(count));
    return n;
  }
  const Value* v = lookup(t.text);
  if (v && v->kind == Value::Kind::Function) {
    auto fn = v->function;
    FnNode n = node(FnNode::Op::Call, args(t.text));
    n.fn = fn;
    size_t want = fn->internal >= 0 ? size_t(std::max(internal_function_arity(fn->internal), 0)) : fn->params.size();
    if (fn->internal >= 0 && internal_function_arity(fn->internal) < 0)
      unsupported(t.loc, "internal function " + internal_function_name(fn->internal));
    else if (fn->opaque)
      unsupported(t.loc, "pattern, pigment and spline functions");
    else if (n.args.size() != want)
      fail(t.loc, "function " + t.text + " takes " + std::to_string(want) + " arguments, given " +
                      std::to_string(n.args.size()));
    return n;
  }
  // Anything else is a constant of the scene: pi, clock, a declared float,
  // a vector's component (V.x), an array element.
  unget(t);
  Value c = parse_postfix(parse_primary());
  if (c.kind != Value::Kind::Float)
    fail(t.loc, std::string("function bodies take floats; '") + t.text + "' is a " + kind_name(c.kind));
  return constant(c.v[0]);
}

Value Parser::call_function(const Token& name, const FunctionDef& f) {
  std::vector<double> args;
  if (peek_raw().sym("(")) {
    next();
    if (!accept_sym(")")) {
      do args.push_back(parse_float());
      while (accept_sym(","));
      expect_sym(")", "after the function arguments");
    }
  } else {
    fail(name.loc, "expected '(' after function " + name.text);
  }
  size_t want = f.internal >= 0 ? size_t(std::max(internal_function_arity(f.internal), 0)) : f.params.size();
  if (!f.opaque && (f.internal < 0 || internal_function_arity(f.internal) >= 0) && args.size() != want)
    fail(name.loc, "function " + name.text + " takes " + std::to_string(want) + " arguments, given " +
                       std::to_string(args.size()));
  double out = 0.0;
  if (!eval_function(f, args.data(), args.size(), out))
    unsupported(name.loc, f.opaque ? "pattern, pigment and spline functions"
                                   : "internal function " + internal_function_name(f.internal));
  return Value::number(out);
}

Value Parser::parse_spline_decl(const Token& kw) {
  expect_sym("{", "after spline");
  auto s = std::make_shared<SplineDef>();
  s->terms = 2;  // as POV-Ray: at least two terms; a float entry fills them all
  if (auto base = take_declared(Value::Kind::Spline)) *s = *base->spline;
  for (;;) {
    Token t = peek();
    if (t.sym("}")) {
      next();
      break;
    }
    if (t.kind == TokenKind::End) fail(kw.loc, "spline { is not closed");
    if (t.ident("linear_spline") || t.ident("quadratic_spline") || t.ident("cubic_spline") ||
        t.ident("natural_spline")) {
      next();
      s->kind = t.text == "linear_spline"      ? SplineDef::Kind::Linear
                : t.text == "quadratic_spline" ? SplineDef::Kind::Quadratic
                : t.text == "cubic_spline"     ? SplineDef::Kind::Cubic
                                               : SplineDef::Kind::Natural;
      continue;
    }
    double time = parse_float();
    accept_sym(",");
    Token at = peek();
    Value p = numeric(parse_expression(), at.loc);
    accept_sym(",");
    std::array<double, 5> pt{};
    for (int i = 0; i < 5; ++i) pt[size_t(i)] = p.terms == 1 ? p.v[0] : i < p.terms ? p.v[size_t(i)] : 0.0;
    s->terms = std::max(s->terms, p.terms);
    // Sorted by time; a time given again replaces its point (POV-Ray ignores
    // a repeat of the last time).
    size_t i = 0;
    while (i < s->times.size() && s->times[i] < time) ++i;
    if (i < s->times.size() && s->times[i] == time) {
      if (i + 1 != s->times.size()) s->points[i] = pt;
      continue;
    }
    s->times.insert(s->times.begin() + long(i), time);
    s->points.insert(s->points.begin() + long(i), pt);
  }
  if (s->times.empty()) fail(kw.loc, "a spline needs at least one point");
  Value v;
  v.kind = Value::Kind::Spline;
  v.spline = s;
  return v;
}

Value Parser::call_spline(const Token& name, const SplineDef& s) {
  expect_sym("(", ("after spline " + name.text).c_str());
  double t = parse_float();
  SplineDef copy;
  const SplineDef* use = &s;
  if (accept_sym(",")) {
    Token k = next();
    copy = s;
    if (k.ident("linear_spline")) copy.kind = SplineDef::Kind::Linear;
    else if (k.ident("quadratic_spline")) copy.kind = SplineDef::Kind::Quadratic;
    else if (k.ident("cubic_spline")) copy.kind = SplineDef::Kind::Cubic;
    else if (k.ident("natural_spline")) copy.kind = SplineDef::Kind::Natural;
    else fail(k.loc, "expected a spline type after ',' in " + name.text + "( )");
    use = &copy;
  }
  expect_sym(")", ("after the argument of spline " + name.text).c_str());
  std::array<double, 5> r = eval_spline(*use, t);
  if (use->terms == 1) return Value::number(r[0]);
  Value v;
  v.kind = Value::Kind::Vector;
  v.terms = use->terms;
  for (int i = 0; i < 5; ++i) v.v[size_t(i)] = i < v.terms ? r[size_t(i)] : 0.0;
  return v;
}

}  // namespace lucent::pov
