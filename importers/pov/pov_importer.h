// The POV-Ray 3.7 SDL importer: reads a .pov file (and what it #includes)
// into the neutral SceneDesc. This header is its only public face.
//
// Design
// ------
// 1. Lexer (pov_lexer): each file's text becomes a vector of tokens, each
//    with its SourceLoc: numbers, strings (escapes decoded), identifiers
//    (keywords are identifiers the parser knows), symbols, and `#name`
//    directives. Line comments and nested block comments are dropped; an
//    unterminated comment or string is an error at its start.
// 2. Token stream (pov_tokens): a stack of sources. A source is a token range
//    of one lexed file: a whole file for #include, a macro's body for a
//    call. Because every range is kept, #while/#for loops jump back to their
//    condition and #macro bodies replay by index. Directives are executed in
//    the stream itself, so the scene parser never sees them; a false #if
//    branch is skipped token by token, counting nested blocks.
// 3. Symbols: one global scope and a stack of local scopes (one per macro
//    call and per include file). #declare assigns to the innermost scope that
//    already has the name, else the global one; #local to the innermost.
// 4. Expressions (pov_expressions, pov_functions): values are floats,
//    vectors of 2-5 terms, colours (5 terms: r g b filter transmit) and
//    strings, with POV-Ray's promotion (a float fills every term; a shorter
//    vector is padded with zeros), `?:`, `|`, `&`, comparisons, `.x .red .t`
//    and the common built-ins. rand/seed follow POV-Ray's generator exactly
//    (a 32-bit LCG: s = s * 1812433253 + 12345, value s / (2^32 - 1)).
//    Declared objects, textures, pigments, normals, finishes, interiors,
//    cameras, lights, arrays, macros, functions and splines are values too.
//    User functions (pov_function_parse, pov_function_eval) are compiled once
//    into expression trees (declared floats read at declaration, as POV-Ray);
//    splines evaluate with POV-Ray's four interpolations; trace(), inside(),
//    min_extent() and max_extent() build the object render-ready once and ask
//    the same geometry that renders (pov_object_queries).
//    Errors raised inside macros and included files carry their call chain
//    ("\n  in macro M called from f.pov:3:1", innermost first).
// 5. Scene parser (pov_scene, pov_objects, pov_materials, pov_patterns,
//    pov_normals, pov_textures, pov_shapes, pov_atmosphere): camera (through
//    resolve_pov_camera), lights, global settings, background, sky_sphere,
//    fog, shapes, CSG and materials (layered and patterned textures,
//    normals), into a parse tree whose textures follow later transforms; the
//    tree is flattened into SceneDesc at the end.
//
// Features that are parsed but not rendered yet (photons, media,
// unsupported patterns and shapes, ...) give one warning per feature
// and kind of statement; with PovOptions::strict they are errors instead.
//
// Limits, so that bad input cannot hang or crash the parser (PovOptions, with
// these defaults): 32 nested include files, 100 nested macro calls,
// 1,000,000 iterations per loop, 10,000,000 elements per array, 50,000,000
// tokens read in all, about 4 GiB of scene data (arrays, objects, meshes);
// and 400 nested expressions or blocks (fixed: it guards the C++ stack).
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "core/base/source_loc.h"
#include "core/desc/scene_desc.h"

namespace lucent {

// A warning from the importer: where, and what.
struct PovWarning {
  SourceLoc loc;
  std::string message;
};

struct PovOptions {
  // Folders searched for #include after the scene's own folder and before
  // POV-Ray's standard include folder.
  std::vector<std::string> include_paths;
  // The standard include folder; searched last.
  std::string system_include_path = "/usr/share/povray-3.7/include";
  // NAME=VALUE pairs declared before the scene is read (POV-Ray's Declare=).
  // VALUE is a float, or a string when it is not a number.
  std::vector<std::pair<std::string, std::string>> declares;
  // The animation values the scene sees, as POV-Ray declares them: for a
  // still image clock is Clock= (+K) and the others are 0 (clock_on false);
  // for frame N of an animation they follow POV-Ray's frame arithmetic.
  double clock = 0.0;
  double clock_delta = 0.0;
  bool clock_on = false;
  double frame_number = 0.0, initial_frame = 0.0, final_frame = 0.0;
  double initial_clock = 0.0, final_clock = 0.0;
  // image_width and image_height as the scene sees them (the render's size).
  int image_width = 320, image_height = 240;
  // Limits (see the top of this file); each error names its option.
  int max_include_depth = 32;
  int max_macro_depth = 100;  // POV-Ray 3.7 stops at 98 (its 100 symbol tables)
  long max_loop_iterations = 1000000;
  long max_array_elements = 10000000;
  uint64_t max_tokens = 50000000;
  uint64_t max_scene_bytes = uint64_t(4) << 30;
  // When set, the only folder the scene may touch: #include, #fopen (read
  // and write), height_field and file_exists() see nothing outside it, and
  // the current folder is no longer a place #write may write to. The fuzzer
  // confines scenes to a temporary folder this way.
  std::string sandbox_dir;
  // Unsupported features become errors instead of warnings.
  bool strict = false;
  // Receives warnings and #debug/#warning text; null: printed to stderr.
  std::function<void(const PovWarning&)> warning_sink;
};

// Parses the scene. Throws lucent::Error (message "file:line:column: text")
// on any error in the input.
SceneDesc load_pov_scene(const std::string& path, const PovOptions& opts);

// The same for scene text held in memory; `name` is used in locations and
// #include searches start in its folder.
SceneDesc load_pov_string(const std::string& text, const std::string& name,
                          const PovOptions& opts);

}  // namespace lucent
