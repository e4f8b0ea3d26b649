// NaN and infinity in a glTF file are errors naming where they are: a float
// accessor's element (positions here; every float accessor is read the same
// way); JSON has no NaN, and a literal such as 1e400 is refused by the parser.
#include <cmath>
#include <limits>

#include "tests/gltf/gltf_test_util.h"

namespace lucent::gltf_test {
namespace {

// Loads `text` as a .gltf file and returns the error ("" when it loaded).
std::string error_of_text(const std::string& text) {
  std::filesystem::path p = temp_dir() / "not_finite.gltf";
  write_file(p, text);
  std::vector<std::string> w;
  try {
    load_gltf_scene(p.string(), quiet_options(&w));
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

// The triangle document as text with the number 7777.25 replaced by `literal`.
std::string with_literal(const std::function<void(json&)>& edit, const std::string& literal) {
  Bin bin;
  json doc = with_buffer(triangle_doc(bin), bin);
  edit(doc);
  std::string text = doc.dump();
  size_t at = text.find("7777.25");
  EXPECT_NE(at, std::string::npos);
  if (at != std::string::npos) text.replace(at, 7, literal);
  return text;
}

TEST(GltfNotFinite, NanInAnAccessorNamesTheElement) {
  Bin bin;
  json doc = triangle_doc(bin);
  std::vector<float> pos = {0, 0, 0, 1, std::numeric_limits<float>::quiet_NaN(), 0, 0, 1, 0};
  bin.bytes.clear();
  bin.add(pos);
  std::string e = error_of_text(with_buffer(doc, bin).dump());
  EXPECT_NE(e.find("accessor 0: element 1 component 1 is not a finite number (NaN or infinity)"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("attributes.POSITION"), std::string::npos) << e;
}

TEST(GltfNotFinite, InfinityLiteralsInTheJsonAreRefused) {
  // tinygltf's JSON parser refuses a number that overflows a double, so no
  // infinity reaches a node, material or light (the importer's own checks of
  // those numbers are a second line); the error names the file and the literal.
  std::string e = error_of_text(with_literal([](json& d) { d["nodes"][0]["translation"] = {0, 7777.25, 0}; }, "1e400"));
  EXPECT_NE(e.find("not_finite.gltf: cannot load glTF:"), std::string::npos) << e;
  EXPECT_NE(e.find("number overflow parsing '1e400'"), std::string::npos) << e;
  e = error_of_text(with_literal(
      [](json& d) {
        d["materials"] = json::array({{{"pbrMetallicRoughness", {{"metallicFactor", 7777.25}}}}});
        d["meshes"][0]["primitives"][0]["material"] = 0;
      },
      "-1e999"));
  EXPECT_NE(e.find("number overflow parsing '-1e999'"), std::string::npos) << e;
}

}  // namespace
}  // namespace lucent::gltf_test
