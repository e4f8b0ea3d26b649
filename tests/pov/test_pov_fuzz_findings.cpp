// SDL inputs from fuzz_sdl's findings (tests/fuzz/regressions/fuzz_sdl) and
// their relatives: a number where the parser needs an int (a mesh2 face
// index, a texture index, chr(), substr(), str(), rand(), seed(), an array
// index or size, dimension_size(), octaves, ...) that is NaN, infinite or
// outside int's range must give a clear error at the number, not an
// undefined C++ conversion.
#include <gtest/gtest.h>

#include <string>

#include "core/base/error.h"
#include "importers/pov/pov_importer.h"

namespace lucent {
namespace {

std::string error_of(const std::string& text) {
  PovOptions o;
  o.system_include_path.clear();
  o.warning_sink = [](const PovWarning&) {};
  try {
    load_pov_string(text, "f.pov", o);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

void expect_error(const std::string& text, const std::string& part) {
  std::string e = error_of(text);
  EXPECT_NE(e.find(part), std::string::npos) << "for: " << text << "\nerror was: '" << e << "'";
}

TEST(PovFuzzFindings, Mesh2FaceIndexOutsideIntRange) {
  // The fuzzer's input: a face index of 5.55556e+16.
  expect_error(
      "mesh2 { vertex_vectors { 3, <0,0,0>, <1,0,0>, <0,1,0> }\n"
      "  face_indices { 1, <0, 1, 5.55556e16> } }\n",
      "f.pov:2:21: expected an integer, not 5.55556e+16");
}

TEST(PovFuzzFindings, CountsAndIndicesThatAreNotInts) {
  // A NaN never reaches the count: sqrt(-1) is refused where it is computed
  // (as POV-Ray does); a count too large for a mesh is refused at the count.
  expect_error("#declare N = sqrt(-1);\nmesh2 { vertex_vectors { N } }\n",
               "f.pov:1:19: sqrt of negative number");
  expect_error("mesh2 { vertex_vectors { 1e300 } }\n",
               "f.pov:1:26: vertex_vectors: count");
  expect_error("mesh2 { vertex_vectors { 1e300 } }\n", "(kMaxMeshElements)");
  expect_error("#declare C = chr(1e300);\n", "f.pov:1:18: expected an integer, not 1e+300");
  expect_error("#declare S = substr(\"abc\", 1e20, 1);\n", "expected an integer, not 1e+20");
  expect_error("#declare S = str(1, -2147483648, 0);\n", "expected an integer, not -2.14748e+09");
  expect_error("#declare R = seed(1e300);\n", "seed(): the seed must be a finite number");
  expect_error("#declare R = seed(1);\n#declare X = rand(1e12);\n",
               "expected an integer, not 1e+12");
  expect_error("#declare A = array[3];\n#declare A[1e10] = 1;\n", "expected an integer, not 1e+10");
  expect_error("#declare A = array[1e300];\n", "(PovOptions::max_array_elements), not 1e+300");
  expect_error("#declare A = array[3];\n#declare D = dimension_size(A, 1e19);\n",
               "expected an integer, not 1e+19");
  expect_error("sphere { 0, 1 pigment { bozo octaves 1e30 } }\n", "expected an integer, not 1e+30");
}

TEST(PovFuzzFindings, TheUsualIntsStillWork) {
  EXPECT_EQ(
      error_of("#declare S = substr(\"abcdef\", 2, 3);\n#if (strcmp(S, \"bcd\") != 0) #error "
               "\"substr\" #end\n"
               "#declare C = chr(65);\n#declare T = str(1.5, -6, 2);\n"
               "#if (strcmp(T, \"001.50\") != 0) #error concat(\"str gave \", T) #end\n"
               "#declare R = rand(seed(42));\n#declare A = array[2][3];\n#declare A[1][2] = 5;\n"
               "#if (dimension_size(A, 2) != 3) #error \"dims\" #end\n"
               "mesh2 { vertex_vectors { 3, <0,0,0>, <1,0,0>, <0,1,0> } face_indices { 1, <0,1,2> "
               "} }\n"),
      "");
}

}  // namespace
}  // namespace lucent
