// SDL language features: user functions (built-ins, calls between functions,
// sum/prod, functions.inc internals), splines of the four kinds (values
// checked against POV-Ray 3.7's own output), trace/inside/min_extent/
// max_extent on real geometry, vturbulence, optional macro parameters, the
// call chain in errors from macros and include files, the animation values,
// and the configurable limits.
#include <filesystem>
#include <fstream>

#include "importers/pov/pov_diagnostics.h"
#include "tests/pov/pov_test_util.h"

namespace lucent::pov {
namespace {

using test::Parsed;
using test::parse_error;

Vec3 vec(const Parsed& p, const std::string& name) { return p.get(name).vec3(); }

TEST(PovLanguage, UserFunctionsEvaluate) {
  Parsed p(
      "#declare K = 2;\n"
      "#declare F = function(x, y) { x*x + y*K + 3 }\n"
      "#declare G = function { F(x, y) * 2 + select(z, -1, 0, 1) + min(x, y, z) + pow(2, 3) + sum(i, 1, 4, i) }\n"
      "#declare H = function(a) { (a > 1 ? 10 : 20) + prod(j, 1, 4, j) + abs(-a) + max(a, 7) + (a = 2 & a < 3) }\n"
      "#declare T = function(t) { sin(t) * sin(t) + cos(t) * cos(t) + floor(2.7) + mod(7, 3) + atan2(0, 1) }\n"
      "#declare A = F(1, 2); #declare B = G(1, 2, 3); #declare C = H(2); #declare D = T(0.3);\n"
      "#declare K = 100; #declare E = F(1, 2);\n");
  EXPECT_DOUBLE_EQ(p.num("A"), 8.0);   // POV-Ray 3.7 prints 8.000
  EXPECT_DOUBLE_EQ(p.num("B"), 36.0);  // POV-Ray 3.7 prints 36.000
  EXPECT_DOUBLE_EQ(p.num("C"), 10.0 + 24.0 + 2.0 + 7.0 + 1.0);
  EXPECT_NEAR(p.num("D"), 1.0 + 2.0 + 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(p.num("E"), 8.0);  // K was read when F was declared
}

TEST(PovLanguage, FunctionsIncInternals) {
  Parsed p(
      "#include \"functions.inc\"\n"
      "#declare S = f_sphere(3, 4, 0, 1); #declare R = f_r(3, 4, 0); #declare Tor = f_torus(3, 0, 0, 2, 0.5);\n"
      "#declare N = f_noise3d(0.3, 0.2, 0.1);\n"
      "#declare W = function { f_sphere(x, y, z, 2) * 2 }  #declare WS = W(0, 0, 5);\n");
  EXPECT_DOUBLE_EQ(p.num("S"), 4.0);
  EXPECT_DOUBLE_EQ(p.num("R"), 5.0);
  EXPECT_DOUBLE_EQ(p.num("Tor"), 0.5);
  EXPECT_NEAR(p.num("N"), 0.3734, 5e-5);  // POV-Ray 3.7: 0.3734
  EXPECT_DOUBLE_EQ(p.num("WS"), 6.0);
}

TEST(PovLanguage, FunctionErrorsAreClear) {
  EXPECT_NE(parse_error("#declare F = function(a) { a }\n#declare X = F(1, 2);").find("takes 1 arguments, given 2"),
            std::string::npos);
  EXPECT_NE(parse_error("#declare F = function(a) { a + Nope }").find("undeclared identifier 'Nope'"),
            std::string::npos);
  EXPECT_NE(parse_error("#declare F = function(a) { sqrt(a, a) }").find("sqrt() takes 1 arguments"),
            std::string::npos);
  EXPECT_NE(parse_error("#declare F = function(a, a) { a }").find("given twice"), std::string::npos);
  // A pattern function parses, warns, and evaluates to 0.
  Parsed p("#declare P = function { pattern { checker } }\n#declare V = P(0.5, 0.5, 0.5);");
  EXPECT_DOUBLE_EQ(p.num("V"), 0.0);
  ASSERT_FALSE(p.warnings.empty());
  EXPECT_NE(p.warnings[0].message.find("pattern"), std::string::npos);
}

TEST(PovLanguage, SplinesMatchPovRay) {
  Parsed p(
      "#declare S = spline { cubic_spline -1, <0,0,0>, 0, <1,0,0>, 1, <1,1,0>, 2, <0,1,0>, 3, <0,0,1> }\n"
      "#declare N = spline { natural_spline 0, 0, 1, 1, 2, 0, 3, 2 }\n"
      "#declare L = spline { linear_spline 0, <0,0> 1, <2,4> }\n"
      "#declare Q = spline { quadratic_spline 0, 0, 1, 1, 2, 4, 3, 9 }\n"
      "#declare Copy = spline { S linear_spline }\n"
      "#declare S5 = S(0.5); #declare N15 = N(1.5); #declare L25 = L(0.25); #declare Q25 = Q(2.5);\n"
      "#declare Q05 = Q(0.5); #declare SL = S(0.5, linear_spline); #declare C5 = Copy(0.5);\n"
      "#declare Before = L(-3); #declare After = L(7); #declare Edge = S(-0.5);\n");
  // The values POV-Ray 3.7.0 prints for the same scene.
  Vec3 s5 = vec(p, "S5");
  EXPECT_NEAR(s5.x, 1.125, 1e-12);
  EXPECT_NEAR(s5.y, 0.5, 1e-12);
  EXPECT_NEAR(p.get("N15").v[0], 0.425, 1e-12);
  EXPECT_EQ(p.get("N15").terms, 2);  // a float spline still gives (at least) 2 terms
  EXPECT_NEAR(p.get("L25").v[1], 1.0, 1e-12);
  EXPECT_NEAR(p.get("Q25").v[0], 6.25, 1e-12);
  EXPECT_NEAR(p.get("Q05").v[0], 0.25, 1e-12);
  EXPECT_NEAR(vec(p, "SL").x, 1.0, 1e-12);
  EXPECT_NEAR(vec(p, "SL").y, 0.5, 1e-12);
  EXPECT_NEAR(vec(p, "C5").y, 0.5, 1e-12);
  EXPECT_DOUBLE_EQ(p.get("Before").v[0], 0.0);  // clamped to the ends
  EXPECT_DOUBLE_EQ(p.get("After").v[1], 4.0);
  EXPECT_DOUBLE_EQ(vec(p, "Edge").x, 1.0);  // a cubic spline holds its second point before it
  EXPECT_NE(parse_error("#declare S = spline { linear_spline }").find("at least one point"), std::string::npos);
}

TEST(PovLanguage, ObjectQueriesUseTheGeometry) {
  Parsed p(
      "#declare B = box { <-1,-1,-1>, <1,2,3> translate x }\n"
      "#declare Nrm = <9,9,9>;\n"
      "#declare P = trace(B, <0,0,-10>, z, Nrm);\n"
      "#declare Miss = trace(B, <0,0,-10>, -z, Nm2);\n"
      "#declare Lo = min_extent(B); #declare Hi = max_extent(B);\n"
      "#declare In = inside(B, <1,0,0>); #declare Out = inside(B, <5,0,0>);\n"
      "#declare D = difference { sphere { 0, 2 } sphere { <0,0,-2>, 1 } }\n"
      "#declare PD = trace(D, <0,0,-10>, z);\n"
      "#declare VT = vturbulence(2, 0.5, 6, <0.1,0.2,0.3>);\n");
  EXPECT_EQ(vec(p, "P"), Vec3(0, 0, -1));  // POV-Ray: <0,0,-1>, normal <0,0,-1>
  EXPECT_EQ(vec(p, "Nrm"), Vec3(0, 0, -1));
  EXPECT_EQ(vec(p, "Miss"), Vec3(0.0));
  EXPECT_EQ(vec(p, "Nm2"), Vec3(0.0));
  EXPECT_EQ(vec(p, "Lo"), Vec3(0, -1, -1));
  EXPECT_EQ(vec(p, "Hi"), Vec3(2, 2, 3));
  EXPECT_DOUBLE_EQ(p.num("In"), 1.0);
  EXPECT_DOUBLE_EQ(p.num("Out"), 0.0);
  EXPECT_NEAR(vec(p, "PD").z, -1.0, 1e-9);  // the CSG's carved-out surface, not the outer sphere
  Vec3 vt = vec(p, "VT");  // POV-Ray 3.7: <-0.04919, -0.20718, -0.55488>
  EXPECT_NEAR(vt.x, -0.04919, 1e-5);
  EXPECT_NEAR(vt.y, -0.20718, 1e-5);
  EXPECT_NEAR(vt.z, -0.55488, 1e-5);
  EXPECT_NE(parse_error("#declare X = trace(3, <0,0,0>, z);").find("needs an object"), std::string::npos);
}

TEST(PovLanguage, OptionalMacroParameters) {
  Parsed p(
      "#macro M(A, optional B, optional C)\n"
      "  #ifdef (B) #declare GotB = B; #else #declare GotB = -1; #end\n"
      "  #ifdef (C) #declare GotC = C; #else #declare GotC = -1; #end\n"
      "#end\n"
      "M(1) #declare R1 = GotB; #declare R1c = GotC;\n"
      "M(1, , 3) #declare R2 = GotB; #declare R2c = GotC;\n"
      "M(1, 2) #declare R3 = GotB;\n");
  EXPECT_DOUBLE_EQ(p.num("R1"), -1.0);
  EXPECT_DOUBLE_EQ(p.num("R1c"), -1.0);
  EXPECT_DOUBLE_EQ(p.num("R2"), -1.0);
  EXPECT_DOUBLE_EQ(p.num("R2c"), 3.0);
  EXPECT_DOUBLE_EQ(p.num("R3"), 2.0);
  EXPECT_NE(parse_error("#macro M(A, B) #end\nM(1)").find("takes 2 arguments, given 1 (B is not optional)"),
            std::string::npos);
  EXPECT_NE(parse_error("#macro M(A, B) #end\nM(, 2)").find("argument 1 (A) is missing and not optional"),
            std::string::npos);
  EXPECT_NE(parse_error("#macro M(A, A) #end").find("two parameters named 'A'"), std::string::npos);
}

TEST(PovLanguage, LocalFromAMacroValueStaysInTheCallersScope) {
  Parsed p(
      "#macro Value() #local Q = 5; Q #end\n"
      "#macro Outer() #local V = Value(); #declare Seen = V; #end\n"
      "Outer()\n");
  EXPECT_DOUBLE_EQ(p.num("Seen"), 5.0);
}

TEST(PovLanguage, ErrorsNameTheMacroAndIncludeChain) {
  namespace fs = std::filesystem;
  fs::path dir = fs::temp_directory_path() / "lucent_pov_chain";
  fs::create_directories(dir);
  std::ofstream(dir / "inner.inc") << "#macro Boom(A)\n  #declare X = A + Nope;\n#end\n";
  std::ofstream(dir / "main.pov") << "#version 3.7;\n#include \"inner.inc\"\n#macro Wrap() Boom(1) #end\n\nWrap()\n";
  try {
    PovOptions o;
    o.warning_sink = [](const PovWarning&) {};
    load_pov_scene((dir / "main.pov").string(), o);
    FAIL() << "no error";
  } catch (const Error& e) {
    std::string m = e.what();
    EXPECT_NE(m.find("inner.inc:2:20: undeclared identifier 'Nope'"), std::string::npos) << m;
    size_t boom = m.find("\n  in macro Boom called from " + (dir / "main.pov").string() + ":3:15");
    size_t wrap = m.find("\n  in macro Wrap called from " + (dir / "main.pov").string() + ":5:1");
    EXPECT_NE(boom, std::string::npos) << m;
    EXPECT_NE(wrap, std::string::npos) << m;
    EXPECT_LT(boom, wrap);  // innermost first
    // The diagnostic puts the chain after the source line and caret.
    std::string d = format_pov_diagnostic(e);
    EXPECT_NE(d.find("error: undeclared identifier 'Nope'\n  #declare X = A + Nope;\n"), std::string::npos) << d;
    EXPECT_NE(d.find("^\n  in macro Boom"), std::string::npos) << d;
  }
  // An error in an included file names the #include.
  std::ofstream(dir / "bad.inc") << "#declare Y = 1 +;\n";
  std::ofstream(dir / "inc.pov") << "\n#include \"bad.inc\"\n";
  try {
    PovOptions o;
    load_pov_scene((dir / "inc.pov").string(), o);
    FAIL() << "no error";
  } catch (const Error& e) {
    std::string m = e.what();
    EXPECT_NE(m.find("bad.inc:1:17"), std::string::npos) << m;
    EXPECT_NE(m.find("\n  in file " + fs::weakly_canonical(dir / "bad.inc").string() + " included from " +
                     (dir / "inc.pov").string() + ":2:1"),
              std::string::npos)
        << m;
  }
  fs::remove_all(dir);
}

TEST(PovLanguage, AnimationValuesComeFromTheOptions) {
  PovOptions o;
  o.clock = 0.25;
  o.image_width = 640;
  o.image_height = 480;
  Parsed still("#declare C = clock; #declare On = clock_on; #declare D = clock_delta; #declare F = frame_number;\n"
               "#declare IF = initial_frame; #declare FF = final_frame; #declare W = image_width; #declare H = image_height;",
               o);
  EXPECT_DOUBLE_EQ(still.num("C"), 0.25);
  EXPECT_DOUBLE_EQ(still.num("On"), 0.0);
  EXPECT_DOUBLE_EQ(still.num("D"), 0.0);
  EXPECT_DOUBLE_EQ(still.num("F"), 0.0);
  EXPECT_DOUBLE_EQ(still.num("IF"), 0.0);  // POV-Ray declares 0 for a still image
  EXPECT_DOUBLE_EQ(still.num("FF"), 0.0);
  EXPECT_DOUBLE_EQ(still.num("W"), 640.0);
  EXPECT_DOUBLE_EQ(still.num("H"), 480.0);
}

TEST(PovLanguage, LimitsAreOptionsWithClearMessages) {
  PovOptions o;
  o.max_loop_iterations = 10;
  EXPECT_NE(parse_error("#declare I = 0; #while (I < 11) #declare I = I + 1; #end", o)
                .find("loop ran more than 10 times (PovOptions::max_loop_iterations)"),
            std::string::npos);
  EXPECT_EQ(parse_error("#declare I = 0; #while (I < 10) #declare I = I + 1; #end", o), "");
  o = {};
  o.max_macro_depth = 5;
  EXPECT_NE(parse_error("#macro R(N) #if (N > 0) R(N - 1) #end #end R(6)", o).find("more than 5"),
            std::string::npos);
  EXPECT_EQ(parse_error("#macro R(N) #if (N > 0) R(N - 1) #end #end R(4)", o), "");
  o = {};
  o.max_array_elements = 100;
  EXPECT_NE(parse_error("#declare A = array[10][11];", o).find("larger than 100 (PovOptions::max_array_elements)"),
            std::string::npos);
  o = {};
  o.max_scene_bytes = 1 << 20;
  EXPECT_NE(parse_error("#declare A = array[1000000];", o).find("PovOptions::max_scene_bytes"), std::string::npos);
  o = {};
  o.max_tokens = 1000;
  EXPECT_NE(parse_error("#declare I = 0; #while (I < 1000) #declare I = I + 1; #end", o).find("PovOptions::max_tokens"),
            std::string::npos);
}

TEST(PovLanguage, ArrayElementsStartBlocks) {
  Parsed p(
      "#declare Pig = array[2] { pigment { rgb <1,0,0> }, pigment { rgb <0,1,0> } }\n"
      "#declare Col = array[2] { rgb <0,0,1>, rgb <1,1,0> }\n"
      "#declare Fin = array[1] { finish { phong 0.7 } }\n"
      "sphere { 0, 1 pigment { Pig[1] } finish { Fin[0] } }\n"
      "sphere { 0, 1 pigment { Col[1] } }\n");
  ASSERT_EQ(p.scene.objects.size(), 2u);
  const MaterialDesc& a = p.scene.materials[size_t(p.scene.objects[0].material)];
  const MaterialDesc& b = p.scene.materials[size_t(p.scene.objects[1].material)];
  EXPECT_EQ(a.pigment.color.rgb, Color(0, 1, 0));
  EXPECT_DOUBLE_EQ(a.finish.phong, 0.7);
  EXPECT_EQ(b.pigment.color.rgb, Color(1, 1, 0));
}

TEST(PovLanguage, FileWriteThenReadBack) {
  namespace fs = std::filesystem;
  fs::path dir = fs::temp_directory_path() / "lucent_pov_fileio";
  fs::create_directories(dir);
  std::ofstream(dir / "s.pov")
      << "#fopen F \"data.txt\" write\n#write (F, \"\\\"Testing 123\\\",\", 5, \",\", <1,2,3>, \"\\n\")\n#fclose F\n"
         "#fopen F \"data.txt\" read\n#read (F, S, N, V)\n#declare Open = defined(F);\n"
         "#fopen G \"data.txt\" read\n#declare Count = 0;\n"
         "#while (defined(G)) #read (G, X) #declare Count = Count + 1; #end\n"
         "#fopen H \"../elsewhere.txt\" write\n";
  PovOptions o;
  Parser p(o);
  try {
    p.parse_file((dir / "s.pov").string());
    FAIL() << "writing outside the scene's folder was allowed";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("s.pov:10:10: refusing to write '../elsewhere.txt'"), std::string::npos)
        << e.what();
  }
  // The same text POV-Ray 3.7 writes for this #write.
  std::ifstream in(dir / "data.txt");
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "\"Testing 123\",5,<1,2,3> ");
  EXPECT_EQ(p.lookup("S")->str, "Testing 123");
  EXPECT_DOUBLE_EQ(p.lookup("N")->v[0], 5.0);
  EXPECT_EQ(p.lookup("V")->vec3(), Vec3(1, 2, 3));
  EXPECT_DOUBLE_EQ(p.lookup("Open")->v[0], 0.0);  // everything read: the handle is undefined
  EXPECT_DOUBLE_EQ(p.lookup("Count")->v[0], 3.0);
  EXPECT_FALSE(fs::exists(dir.parent_path() / "elsewhere.txt"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace lucent::pov
