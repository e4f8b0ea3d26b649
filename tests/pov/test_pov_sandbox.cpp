// Where a scene may read and write: #fopen ... read follows #include's rule
// (the scene's folder, the current file's, the include paths), never opens a
// device or a FIFO, and PovOptions::sandbox_dir (the fuzzer's confinement)
// keeps every read and write inside one folder. Found while writing the
// fuzz_sdl target: #fopen read could open any file, /dev/zero included
// (an endless read).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "core/base/error.h"
#include "importers/pov/pov_importer.h"

namespace lucent {
namespace {

namespace fs = std::filesystem;

struct Folder {
  fs::path dir;
  explicit Folder(const std::string& name) : dir(fs::temp_directory_path() / name) {
    fs::remove_all(dir);
    fs::create_directories(dir / "inner");
  }
  ~Folder() { fs::remove_all(dir); }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(dir / name) << text;
    return (dir / name).string();
  }
};

PovOptions sandboxed(const Folder& f) {
  PovOptions o;
  o.system_include_path.clear();
  o.sandbox_dir = (f.dir / "inner").string();
  o.warning_sink = [](const PovWarning&) {};
  return o;
}

std::string error_of(const std::string& path, const PovOptions& o) {
  try {
    load_pov_scene(path, o);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(PovSandbox, FopenReadRefusesDevices) {
  Folder f("lucent_pov_sandbox_dev");
  PovOptions o;
  o.warning_sink = [](const PovWarning&) {};
  std::string s = f.write("s.pov", "#fopen F \"/dev/zero\" read\n#read (F, X)\n");
  std::string err = error_of(s, o);
  EXPECT_NE(err.find("s.pov:1:10: cannot open '/dev/zero' for reading: not a regular file"),
            std::string::npos)
      << err;
}

TEST(PovSandbox, FopenReadRefusesFilesOutsideTheIncludeFolders) {
  Folder f("lucent_pov_sandbox_out");
  f.write("outside.txt", "1, 2\n");
  PovOptions o;
  o.system_include_path.clear();
  std::string s = f.write("inner/s.pov", "#fopen F \"../outside.txt\" read\n#read (F, X)\n");
  std::string err = error_of(s, o);
  EXPECT_NE(err.find("s.pov:1:10: refusing to read '../outside.txt'"), std::string::npos) << err;
  // The same file is readable once its folder is an include path.
  o.include_paths.push_back(f.dir.string());
  EXPECT_EQ(error_of(s, o), "");
}

TEST(PovSandbox, FopenReadStillReadsBesideTheScene) {
  Folder f("lucent_pov_sandbox_ok");
  f.write("inner/data.txt", "3, <1,2,3>\n");
  std::string s = f.write("inner/s.pov",
                          "#fopen F \"data.txt\" read\n#read (F, N, V)\n"
                          "#if (N != 3 | V.z != 3) #error \"wrong values\" #end\n");
  EXPECT_EQ(error_of(s, sandboxed(f)), "");
}

TEST(PovSandbox, SandboxConfinesIncludesReadsWritesAndFileExists) {
  Folder f("lucent_pov_sandbox_all");
  f.write("outside.inc", "#declare Outside = 1;\n");
  PovOptions o = sandboxed(f);
  o.include_paths.push_back(f.dir.string());  // an include path outside the sandbox is not enough
  std::string inc = f.write("inner/a.pov", "#include \"outside.inc\"\n");
  EXPECT_NE(error_of(inc, o).find("a.pov:1:1: refusing to include 'outside.inc'"),
            std::string::npos)
      << error_of(inc, o);
  std::string abs = f.write("inner/b.pov", "#include \"/etc/passwd\"\n");
  EXPECT_NE(error_of(abs, o).find("refusing to include '/etc/passwd'"), std::string::npos);
  std::string rd = f.write("inner/c.pov", "#fopen F \"../outside.inc\" read\n");
  EXPECT_NE(error_of(rd, o).find("refusing to read '../outside.inc'"), std::string::npos);
  // Writes: the current folder is no longer a target; only the sandbox is.
  std::string wr = f.write("inner/d.pov",
                           "#fopen F \"" + (fs::current_path() / "x.txt").string() + "\" write\n");
  EXPECT_NE(error_of(wr, o).find("refusing to write"), std::string::npos);
  EXPECT_FALSE(fs::exists(fs::current_path() / "x.txt"));
  std::string ex = f.write("inner/e.pov",
                           "#if (file_exists(\"../outside.inc\")) #error \"seen outside\" #end\n"
                           "#if (!file_exists(\"e.pov\")) #error \"not seen inside\" #end\n");
  EXPECT_EQ(error_of(ex, o), "");
}

}  // namespace
}  // namespace lucent
