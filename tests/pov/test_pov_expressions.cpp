// The SDL expression evaluator: precedence, promotion of floats and vectors,
// colours, component access, comparisons and logic, built-in functions, and
// rand/seed against values printed by POV-Ray 3.7 itself.
#include "tests/pov/pov_test_util.h"

namespace lucent::pov {
namespace {

using test::Parsed;
using test::parse_error;

TEST(PovExpressions, PrecedenceAndUnary) {
  Parsed p("#declare A = 1 + 2 * 3 - 4 / 2;\n#declare B = -(2 + 3) * -2;\n#declare C = !0 + !5;\n"
           "#declare D = 2 * 3 < 7 & 1 | 0;\n#declare E = (1 > 2) ? 10 : 1 = 1 ? 20 : 30;");
  EXPECT_DOUBLE_EQ(p.num("A"), 5.0);
  EXPECT_DOUBLE_EQ(p.num("B"), 10.0);
  EXPECT_DOUBLE_EQ(p.num("C"), 1.0);
  EXPECT_DOUBLE_EQ(p.num("D"), 1.0);
  EXPECT_DOUBLE_EQ(p.num("E"), 20.0);
}

TEST(PovExpressions, VectorPromotion) {
  Parsed p("#declare V = <1, 2, 3> * 2 + 1;\n#declare W = <1, 2> + <1, 1, 1>;\n"
           "#declare X = x * 3 + y;\n#declare L = vlength(<3, 4, 0>);\n#declare C = <1,2,3>.y + V.z;");
  const Value& v = p.get("V");
  EXPECT_EQ(v.kind, Value::Kind::Vector);
  EXPECT_EQ(v.terms, 3);
  EXPECT_DOUBLE_EQ(v.v[0], 3.0);
  EXPECT_DOUBLE_EQ(v.v[2], 7.0);
  const Value& w = p.get("W");
  EXPECT_EQ(w.terms, 3);
  EXPECT_DOUBLE_EQ(w.v[2], 1.0);  // the 2-term vector was padded with 0
  EXPECT_DOUBLE_EQ(p.get("X").v[0], 3.0);
  EXPECT_DOUBLE_EQ(p.get("X").v[1], 1.0);
  EXPECT_DOUBLE_EQ(p.num("L"), 5.0);
  EXPECT_DOUBLE_EQ(p.num("C"), 9.0);
}

TEST(PovExpressions, Colours) {
  Parsed p("#declare A = rgb <1, 0.5, 0.25>;\n#declare B = rgbf <1, 1, 1, 0.9> * 0.5;\n"
           "#declare C = color red 1 green 0.5 transmit 0.3;\n#declare D = srgb <1, 0.5, 0>;\n"
           "#declare E = rgbt <0.1, 0.2, 0.3, 0.4>;\n#declare F = A.red + A.green + C.transmit + E.t;\n"
           "#declare G = rgb 0.5;\n#declare H = color A filter 0.2;");
  const Value& a = p.get("A");
  EXPECT_EQ(a.kind, Value::Kind::Color);
  EXPECT_DOUBLE_EQ(a.v[1], 0.5);
  EXPECT_DOUBLE_EQ(p.get("B").v[3], 0.45);
  EXPECT_DOUBLE_EQ(p.get("C").v[4], 0.3);
  EXPECT_NEAR(p.get("D").v[1], 0.214041, 1e-6);  // sRGB 0.5 decoded
  EXPECT_DOUBLE_EQ(p.get("E").v[4], 0.4);
  EXPECT_DOUBLE_EQ(p.get("E").v[3], 0.0);
  EXPECT_DOUBLE_EQ(p.num("F"), 1.0 + 0.5 + 0.3 + 0.0);
  EXPECT_DOUBLE_EQ(p.get("G").v[2], 0.5);
  EXPECT_DOUBLE_EQ(p.get("H").v[3], 0.2);
  EXPECT_DOUBLE_EQ(p.get("H").v[0], 1.0);
}

TEST(PovExpressions, MathFunctions) {
  Parsed p("#declare A = mod(-7, 3);\n#declare B = div(-7, 2);\n#declare C = int(-2.5);\n"
           "#declare D = log(100) + ln(exp(2));\n#declare E = pow(2, 10) + sqrt(16) + abs(-1);\n"
           "#declare F = min(3, 1, 2) + max(3, 1, 2);\n#declare G = degrees(pi) + radians(180);\n"
           "#declare H = select(-1, 1, 2) + select(0, 1, 2, 3) * 10;\n#declare I = floor(-1.5) + ceil(1.2);\n"
           "#declare J = atan2(1, 1) * 4 + sin(0) + cos(0);\n#declare K = vdot(x, <2, 3, 4>);\n"
           "#declare L = vcross(x, y);\n#declare M = vnormalize(<0, 3, 4>);\n"
           "#declare N = vrotate(x, <0, 0, 90>);\n#declare O = vaxis_rotate(x, z, 90);");
  EXPECT_DOUBLE_EQ(p.num("A"), -1.0);
  EXPECT_DOUBLE_EQ(p.num("B"), -3.0);
  EXPECT_DOUBLE_EQ(p.num("C"), -2.0);
  EXPECT_DOUBLE_EQ(p.num("D"), 4.0);
  EXPECT_DOUBLE_EQ(p.num("E"), 1029.0);
  EXPECT_DOUBLE_EQ(p.num("F"), 4.0);
  EXPECT_DOUBLE_EQ(p.num("G"), 180.0 + M_PI);
  EXPECT_DOUBLE_EQ(p.num("H"), 21.0);
  EXPECT_DOUBLE_EQ(p.num("I"), 0.0);
  EXPECT_NEAR(p.num("J"), M_PI + 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(p.num("K"), 2.0);
  EXPECT_DOUBLE_EQ(p.get("L").v[2], 1.0);
  EXPECT_DOUBLE_EQ(p.get("M").v[2], 0.8);
  // POV-Ray prints <0, 1, 0> for both rotations.
  EXPECT_NEAR(p.get("N").v[1], 1.0, 1e-12);
  EXPECT_NEAR(p.get("N").v[0], 0.0, 1e-12);
  EXPECT_NEAR(p.get("O").v[1], 1.0, 1e-12);
}

TEST(PovExpressions, RandMatchesPovRay) {
  // Values printed by POV-Ray 3.7 for the same calls.
  Parsed p("#declare S = seed(42);\n#declare R1 = rand(S);\n#declare R2 = rand(S);\n"
           "#declare T = seed(-7);\n#declare R3 = rand(T);");
  EXPECT_NEAR(p.num("R1"), 0.7235829112, 1e-10);
  EXPECT_NEAR(p.num("R2"), 0.3299792596, 1e-10);
  EXPECT_NEAR(p.num("R3"), 0.0460728682, 1e-10);
}

TEST(PovExpressions, Strings) {
  Parsed p("#declare A = concat(\"a\", str(-3.14159, -8, 2), \"|\", str(2, 5, 0), \"|\", str(1/3, 0, -1));\n"
           "#declare B = vstr(3, <1, 2, 3>, \", \", 0, 1);\n#declare C = strlen(\"hello\") + asc(\"A\");\n"
           "#declare D = substr(\"abcdef\", 2, 3);\n#declare E = chr(65);\n#declare F = strupr(\"ab\");\n"
           "#declare G = (\"abc\" < \"abd\") + strcmp(\"b\", \"a\") * 10;\n#declare H = val(\"2.5\");");
  EXPECT_EQ(p.str("A"), "a-0003.14|    2|0.333333");  // as POV-Ray prints them
  EXPECT_EQ(p.str("B"), "1.0, 2.0, 3.0");
  EXPECT_DOUBLE_EQ(p.num("C"), 70.0);
  EXPECT_EQ(p.str("D"), "bcd");
  EXPECT_EQ(p.str("E"), "A");
  EXPECT_EQ(p.str("F"), "AB");
  EXPECT_DOUBLE_EQ(p.num("G"), 11.0);
  EXPECT_DOUBLE_EQ(p.num("H"), 2.5);
}

TEST(PovExpressions, Arrays) {
  Parsed p("#declare A = array[3] {1, 2, 3};\n#declare A[1] = 20;\n#declare B = A[0] + A[1] + A[2];\n"
           "#declare M = array[2][2] {{1, 2}, {3, 4}};\n#declare C = M[1][0] + dimension_size(M, 2);\n"
           "#declare E = array[4];\n#declare D = defined(E) + dimensions(M);");
  EXPECT_DOUBLE_EQ(p.num("B"), 24.0);
  EXPECT_DOUBLE_EQ(p.num("C"), 5.0);
  EXPECT_DOUBLE_EQ(p.num("D"), 3.0);
  EXPECT_NE(parse_error("#declare A = array[2];\n#declare B = A[0];").find("not initialised"), std::string::npos);
  EXPECT_NE(parse_error("#declare A = array[2] {1, 2};\n#declare B = A[2];").find("out of range"), std::string::npos);
  Parsed m("#declare Mats = array[2] { material { texture { pigment { rgb x } } },\n"
           "  material { texture { pigment { rgb y } } } }\n"
           "#declare Cols = array[2] { rgb 1, rgb <0.2, 0.1, 0.5,> }\n"
           "sphere { 0, 1 material { Mats[1] } }\nsphere { 0, 1 pigment { Cols[1] } }");
  ASSERT_EQ(m.scene.materials.size(), 2u);
  EXPECT_DOUBLE_EQ(m.scene.materials[0].pigment.color.rgb.g, 1.0);  // material from an array
  EXPECT_DOUBLE_EQ(m.scene.materials[1].pigment.color.rgb.b, 0.5);  // colour array; trailing comma
  // Commas between elements are optional, as in POV-Ray (lemon.inc leaves some out).
  Parsed q("#declare V = array[3] { <1, 2>, <3, 4>\n <5, 6> };\n#declare S = V[2].u + V[1].v;");
  EXPECT_DOUBLE_EQ(q.num("S"), 9.0);
  EXPECT_NE(parse_error("#declare A = array[2] {1, 2, 3};").find("too many"), std::string::npos);
}

TEST(PovExpressions, Constants) {
  PovOptions o;
  o.clock = 0.25;
  Parsed p("#declare A = pi;\n#declare B = clock;\n#declare C = true + on + yes + off;\n#version 3.6;\n#declare D = version;", o);
  EXPECT_DOUBLE_EQ(p.num("A"), M_PI);
  EXPECT_DOUBLE_EQ(p.num("B"), 0.25);
  EXPECT_DOUBLE_EQ(p.num("C"), 3.0);
  EXPECT_DOUBLE_EQ(p.num("D"), 3.6);
}

TEST(PovExpressions, Errors) {
  EXPECT_NE(parse_error("#declare A = 1 +;").find(":1:17: expected an expression"), std::string::npos);
  EXPECT_NE(parse_error("#declare A = B;").find("undeclared identifier 'B'"), std::string::npos);
  EXPECT_NE(parse_error("#declare A = \"s\" + 1;").find("expected a number"), std::string::npos);
  EXPECT_NE(parse_error("#declare A = <1, 2, 3>.t;").find("3 terms"), std::string::npos);
  EXPECT_NE(parse_error("#declare A = sqrt(1, 2);").find("takes 1"), std::string::npos);
  std::string deep(1000, '(');
  EXPECT_NE(parse_error("#declare A = " + deep + "1;").find("nesting too deep"), std::string::npos);
}

}  // namespace
}  // namespace lucent::pov
