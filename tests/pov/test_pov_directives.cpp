// SDL directives: conditionals, loops, switch, macros (parameters, locals,
// recursion), scopes, includes and their search rules, messages, and the
// limits that keep bad input from hanging the parser.
#include <filesystem>
#include <fstream>

#include "tests/pov/pov_test_util.h"

namespace lucent::pov {
namespace {

using test::Parsed;
using test::parse_error;

TEST(PovDirectives, IfElseifElse) {
  Parsed p("#declare A = 2;\n#if (A = 1) #declare R = 10; #elseif (A = 2) #declare R = 20; #else #declare R = 30; #end\n"
           "#if (0) #if (1) #declare Q = 1; #end #else #declare Q = 2; #end\n"
           "#ifdef (A) #declare S = 1; #end\n#ifndef (Nope) #declare T = 1; #else #declare T = 2; #end\n"
           "#if (1) #declare U = 1; #else #declare U = 2; #end");
  EXPECT_DOUBLE_EQ(p.num("R"), 20.0);
  EXPECT_DOUBLE_EQ(p.num("Q"), 2.0);
  EXPECT_DOUBLE_EQ(p.num("S"), 1.0);
  EXPECT_DOUBLE_EQ(p.num("T"), 1.0);
  EXPECT_DOUBLE_EQ(p.num("U"), 1.0);
}

TEST(PovDirectives, WhileAndFor) {
  Parsed p("#declare I = 0; #declare S = 0;\n#while (I < 10) #declare S = S + I; #declare I = I + 1; #end\n"
           "#declare F = 0;\n#for (J, 1, 9, 2) #declare F = F + J; #end\n"
           "#declare N = 0;\n#for (K, 3, 1, -1) #for (L, 1, 2) #declare N = N + 1; #end #end\n"
           "#declare Z = 0;\n#while (0) #declare Z = 1; #end");
  EXPECT_DOUBLE_EQ(p.num("S"), 45.0);
  EXPECT_DOUBLE_EQ(p.num("F"), 25.0);
  EXPECT_DOUBLE_EQ(p.num("N"), 6.0);
  EXPECT_DOUBLE_EQ(p.num("Z"), 0.0);
}

TEST(PovDirectives, SwitchCaseRangeBreak) {
  auto run = [](int v) {
    Parsed p("#declare V = " + std::to_string(v) + ";\n#declare R = 0;\n#switch (V)\n"
             "#case (1) #declare R = R + 1;\n#case (2) #declare R = R + 10; #break\n"
             "#range (3, 5) #declare R = 100; #break\n#else #declare R = -1;\n#end");
    return p.num("R");
  };
  EXPECT_DOUBLE_EQ(run(1), 11.0);  // falls through into case 2
  EXPECT_DOUBLE_EQ(run(2), 10.0);
  EXPECT_DOUBLE_EQ(run(4), 100.0);
  EXPECT_DOUBLE_EQ(run(9), -1.0);
}

TEST(PovDirectives, MacrosWithLocalsAndRecursion) {
  Parsed p("#macro Fact(N) #if (N <= 1) 1 #else N * Fact(N - 1) #end #end\n"
           "#declare F = Fact(6);\n"
           "#macro Add(A, B) #local T = A + B; T #end\n#declare G = Add(2, 3) * 2;\n"
           "#declare T = 7;\n#macro SetGlobal(V) #declare Out = V; #end\nSetGlobal(<1, 2, 3>)\n"
           "#macro Obj(R) sphere { 0, R } #end\n#declare S = Obj(2)\nobject { Obj(3) }");
  EXPECT_DOUBLE_EQ(p.num("F"), 720.0);
  EXPECT_DOUBLE_EQ(p.num("G"), 10.0);
  EXPECT_DOUBLE_EQ(p.num("T"), 7.0);  // the macro's #local T did not leak
  EXPECT_DOUBLE_EQ(p.get("Out").v[2], 3.0);
  EXPECT_EQ(p.get("S").kind, Value::Kind::Object);
  ASSERT_EQ(p.scene.objects.size(), 1u);
  EXPECT_DOUBLE_EQ(std::get<SphereDesc>(p.scene.objects[0].shape).radius, 3.0);
}

TEST(PovDirectives, BareIdentifierArgumentsArePassedByReference) {
  Parsed p("#declare T = 1;\n#declare U = 1;\n#macro Inc(S) #declare S = S + 1 #end\n"
           "Inc(T)\nInc(U + 0)\n#declare O = sphere { 0, 1 }\n"
           "#macro Move(Stuff) #declare Stuff = object { Stuff translate x } #end\nMove(O)");
  EXPECT_DOUBLE_EQ(p.num("T"), 2.0);  // changed through the parameter, even without a ';'
  EXPECT_DOUBLE_EQ(p.num("U"), 1.0);  // an expression is passed by value
  EXPECT_DOUBLE_EQ(p.get("O").object->desc.transform.point(Vec3(0.0)).x, 1.0);
  EXPECT_EQ(p.parser->lookup("Stuff"), nullptr);
}

TEST(PovDirectives, DeclareAndLocalScopes) {
  Parsed p("#declare A = 1;\n#macro M() #local A = 5; #declare A = A + 1; #declare B = A; #end\nM()\n"
           "#declare C = A;\n#undef A\n#ifdef (A) #declare D = 1; #else #declare D = 0; #end");
  EXPECT_DOUBLE_EQ(p.num("B"), 6.0);  // #declare changed the local A
  EXPECT_DOUBLE_EQ(p.num("C"), 1.0);
  EXPECT_DOUBLE_EQ(p.num("D"), 0.0);
  EXPECT_NE(parse_error("#declare sphere = 1;").find("reserved"), std::string::npos);
}

TEST(PovDirectives, CommandLineDeclares) {
  PovOptions o;
  o.declares = {{"Depth", "3"}, {"Name", "abc"}};
  Parsed p("#ifndef (Depth) #declare Depth = 5; #end\n#declare D = Depth * 2;", o);
  EXPECT_DOUBLE_EQ(p.num("D"), 6.0);
  EXPECT_EQ(p.str("Name"), "abc");
}

TEST(PovDirectives, DefaultWithoutTheHash) {
  Parsed p("default { finish { ambient 0.4 } }\nsphere { 0, 1 pigment { rgb 1 } }");
  ASSERT_EQ(p.scene.materials.size(), 1u);
  EXPECT_DOUBLE_EQ(p.scene.materials[0].finish.ambient.r, 0.4);
}

TEST(PovDirectives, IncludeSearchAndRefusal) {
  namespace fs = std::filesystem;
  fs::path dir = fs::temp_directory_path() / "lucent_pov_inc_test";
  fs::create_directories(dir / "extra");
  std::ofstream(dir / "extra" / "mine.inc") << "#declare FromInc = 42;\n#local Hidden = 1;\n";
  std::ofstream(dir / "scene.pov") << "#include \"mine.inc\"\n#include \"colors.inc\"\n#declare R = FromInc;\n"
                                      "#ifdef (Hidden) #declare H = 1; #else #declare H = 0; #end\n";
  PovOptions o;
  o.include_paths = {(dir / "extra").string()};
  o.warning_sink = [](const PovWarning&) {};
  Parser p(o);
  p.parse_file((dir / "scene.pov").string());
  EXPECT_DOUBLE_EQ(p.lookup("R")->v[0], 42.0);
  EXPECT_DOUBLE_EQ(p.lookup("H")->v[0], 0.0);  // an include's #local stays there
  ASSERT_NE(p.lookup("Red"), nullptr);         // from the standard colors.inc
  EXPECT_EQ(p.lookup("Red")->kind, Value::Kind::Color);
  EXPECT_NE(parse_error("#include \"/etc/passwd\"").find("outside the include paths"), std::string::npos);
  EXPECT_NE(parse_error("#include \"../../etc/passwd\"").find("outside the include paths"), std::string::npos);
  EXPECT_NE(parse_error("#include \"no_such_file.inc\"").find("cannot find include file"), std::string::npos);
}

TEST(PovDirectives, MessagesGoToTheSink) {
  Parsed p("#debug \"hello\\n\"\n#warning concat(\"careful \", str(2, 0, 0))");
  ASSERT_EQ(p.warnings.size(), 2u);
  EXPECT_EQ(p.warnings[0].message, "hello\n");
  EXPECT_EQ(p.warnings[1].message, "careful 2");
  EXPECT_EQ(p.warnings[1].loc.line, 2);
  EXPECT_NE(parse_error("#error \"stop here\"").find(":1:1: #error: stop here"), std::string::npos);
}

TEST(PovDirectives, LimitsStopRunawayInput) {
  EXPECT_NE(parse_error("#while (1) #end").find("loop ran more than"), std::string::npos);
  EXPECT_NE(parse_error("#macro R() R() #end R()").find("macro calls nested too deep"), std::string::npos);
  std::filesystem::path self = std::filesystem::temp_directory_path() / "lucent_pov_self.pov";
  std::ofstream(self) << "#include \"lucent_pov_self.pov\"\n";
  try {
    PovOptions o;
    Parser p(o);
    p.parse_file(self.string());
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("nested too deep"), std::string::npos);
  }
}

TEST(PovDirectives, UnbalancedBlocks) {
  EXPECT_NE(parse_error("#if (1)\n#declare A = 1;").find(":1:1: this block has no #end"), std::string::npos);
  EXPECT_NE(parse_error("#if (0)\n#declare A = 1;").find("no #end"), std::string::npos);
  EXPECT_NE(parse_error("#end").find("#end without"), std::string::npos);
  EXPECT_NE(parse_error("#else").find("without #if"), std::string::npos);
  EXPECT_NE(parse_error("#frobnicate").find("unknown directive"), std::string::npos);
}

}  // namespace
}  // namespace lucent::pov
