// The SDL parser's internal interface: one Parser owns the token stream (a
// stack of sources with directives executed in it), the symbol scopes, the
// expression evaluator and the scene statements. Its methods are split over
// pov_tokens.cpp, pov_directives.cpp, pov_expressions.cpp,
// pov_functions.cpp, pov_materials.cpp, pov_patterns.cpp, pov_normals.cpp,
// pov_textures.cpp, pov_objects.cpp and pov_scene.cpp.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "importers/pov/pov_importer.h"
#include "importers/pov/pov_lexer.h"
#include "importers/pov/pov_value.h"

namespace lucent::pov {

struct ObjectProbe;  // pov_object_queries.cpp
struct PovFile;      // pov_fileio.cpp

inline constexpr int kMaxNesting = 400;

class Parser {
 public:
  explicit Parser(const PovOptions& opts);
  SceneDesc parse_file(const std::string& path);
  SceneDesc parse_text(const std::string& text, const std::string& name);

  struct FnScope {
    std::vector<std::string> vars;  // frame slots by name: parameters, then sum()/prod() variables
    int frame_size = 0;
  };

  // ---- token stream (pov_tokens.cpp) ----
  Token next();  // the next token after directives and macro calls
  Token peek();
  // The next token without running directives (operator lookahead). The
  // reference is valid until the parser reads or ungets a token: copy it to
  // keep it. No copy here: the expression grammar asks at every level.
  const Token& peek_raw();
  void unget(const Token& t) { pushback_.push_back(t); }
  bool accept_sym(const char* s);
  bool accept_ident(const char* s);
  Token expect_sym(const char* s, const char* what = nullptr);
  [[noreturn]] void fail(const SourceLoc& loc, const std::string& msg) const;
  void warn(const SourceLoc& loc, const std::string& msg);
  // An unsupported feature: one warning per feature (an error when strict).
  void unsupported(const SourceLoc& loc, const std::string& feature);
  // Skips what follows an unsupported pattern word: a block, a value (and
  // a second after a comma) or a string, if any.
  void skip_feature_argument();
  // Consumes tokens through `close` ("}" or "]") at the current nesting.
  void skip_until(const char* close);
  // Consumes tokens through the `}` matching an already consumed `{`.
  void skip_braced();
  // Consumes `{ ... }` (the opening brace is next).
  void skip_block_after(const Token& keyword);

  // ---- symbols ----
  const Value* lookup(const std::string& name) const;
  // A block may start with a declared identifier of `kind` to copy and
  // override: if the next token is one, consumes it and returns a copy of its
  // value (a copy, because consuming the token may end the scope it lives in).
  std::optional<Value> take_declared(Value::Kind kind);
  void declare(const std::string& name, const Value& v, bool local, const SourceLoc& loc);
  void undeclare(const std::string& name);
  bool is_keyword(const std::string& s) const;

  // ---- expressions (pov_expressions.cpp, pov_functions.cpp) ----
  Value parse_expression();
  double parse_float();      // finite (NaN and infinity are errors)
  // parse_float() as an int: NaN, Inf and values outside int's range are
  // errors at the value (a C++ conversion of those would be undefined).
  int parse_int();
  // `v`, read at `loc`, as an int, with the same checks.
  int int_of(double v, const SourceLoc& loc) const;
  double parse_float_any();  // any value: #if, #elseif and #while conditions
  Vec3 parse_normal_vector();  // a mesh normal: NaN or infinity warned and made zero (repaired)
  void require_finite(const Value& v, const SourceLoc& loc);
  Vec3 parse_vector();
  ColorFT parse_color();  // a colour: `rgb <..>`, `color red 1`, an identifier, a vector
  Value parse_rvalue();   // anything #declare accepts
  bool parse_bool_optional(bool dflt);
  bool starts_float(const Token& t) const;  // whether t can begin a float expression  // an optional float after a flag keyword

  // ---- scene (pov_scene.cpp, pov_objects.cpp, pov_materials.cpp) ----
  bool is_object_start(const Token& t) const;
  PovObject parse_object(const Token& keyword);
  bool try_transform(const Token& t, Transform& out);
  MaterialDesc parse_texture(const MaterialDesc& base);
  // A texture's items up to `close` (a map entry's "]"): pov_textures.cpp.
  MaterialDesc parse_texture_body(const MaterialDesc& base, const char* close, const SourceLoc& open);
  // `texture {A} texture {B} ...` already started with `first`: layers the
  // textures that follow directly (POV-Ray's layered textures).
  MaterialDesc parse_layered_textures(const MaterialDesc& first);
  // The pigment, finish and normal that direct changes go to: the
  // material's own, or its top layer's (failing for a patterned texture).
  struct PlainFields {
    PigmentDesc& pigment;
    FinishDesc& finish;
    std::shared_ptr<NormalDesc>& normal;
  };
  PlainFields top_fields(MaterialDesc& m, const SourceLoc& loc);
  // Puts `above` on top of `below` as layers (below keeps its interior).
  void layer_texture(MaterialDesc& below, const MaterialDesc& above, const SourceLoc& loc);
  // The normal block after `normal` (starting from `current`, the default
  // normal, or a fresh one): pov_normals.cpp.
  std::shared_ptr<NormalDesc> parse_normal(const std::shared_ptr<NormalDesc>& current);
  NormalDesc parse_normal_body(const NormalDesc& base, const char* close, const SourceLoc& open);
  PigmentDesc parse_pigment(const PigmentDesc& base);
  PigmentDesc parse_pigment_body(const PigmentDesc& base, const char* close, const SourceLoc& open);
  bool try_pattern_item(PigmentDesc& p, const Token& t);  // pov_patterns.cpp
  bool try_pattern_modifier(PatternParams& pp, const Token& t);
  static std::optional<PatternKind> pattern_keyword(const std::string& word);
  std::vector<PigmentMapEntry> parse_color_map();
  std::vector<PigmentMapEntry> parse_pigment_map();
  void set_number_of_waves(MaterialDesc& m, int n);
  FinishDesc parse_finish(const FinishDesc& base);
  InteriorDesc parse_interior(const InteriorDesc& base);
  MaterialDesc parse_material(const MaterialDesc& base);
  PovCameraParams parse_camera(const PovCameraParams& base);
  // A looks_like object goes to *looks_like when given, else into the scene.
  LightDesc parse_light(const SourceLoc& loc, const LightDesc* base,
                        std::optional<PovObject>* looks_like);
  // ---- lights' area and looks_like items, sky_sphere, fog (pov_atmosphere.cpp) ----
  bool try_light_item(LightDesc& l, const Token& t, std::optional<PovObject>& looks_like);
  SkySphereDesc parse_sky_sphere(const SourceLoc& loc);
  FogDesc parse_fog(const SourceLoc& loc);
  const MaterialDesc& default_material() const { return default_material_; }
  double assumed_gamma() const { return scene_.globals.assumed_gamma; }

 private:
  struct Source {
    std::shared_ptr<const TokenList> tokens;
    size_t pos = 0, end = 0;
    bool macro = false;
    bool pops_scope = false;
    std::string file;  // for #include searches
    // For error messages: "macro Foo called from" / "file b.inc included from" `from`.
    std::string what;
    SourceLoc from;
  };
  struct Control {
    enum class Kind { If, While, For, Switch };
    Kind kind = Kind::If;
    size_t source = 0;  // index into sources_
    size_t loop_pos = 0;  // While: the #while token; For: the first body token
    std::string var;
    double end = 0.0, step = 1.0, switch_value = 0.0;
    long iterations = 0;
    SourceLoc loc;
  };

  Token raw_next();  // the next token of the innermost source, popping finished ones
  void push_file(const std::string& path, const SourceLoc& from);
  void push_text(const std::string& text, const std::string& name, const SourceLoc& from = {});
  std::string resolve_include(const std::string& name, const SourceLoc& loc) const;
  // The folders a scene may read from, canonical: the scene's, the current
  // file's, PovOptions::include_paths and the system include folder.
  std::vector<std::filesystem::path> read_roots() const;
  // True when `path` lies inside read_roots() (and inside
  // PovOptions::sandbox_dir when that is set).
  bool may_read(const std::string& path) const;
  // file_exists(): `name` is a regular file #include would find and may read.
  bool readable_file(const std::string& name) const;
  void pop_source();
  // Remembers a file the scene read (scene, include, #fopen read), for the
  // command line's output check and so that #fopen write never overwrites it.
  void note_read_file(const std::string& path);
  bool was_read(const std::string& path) const;
  // Counts `bytes` of scene data against PovOptions::max_scene_bytes.
  void account(uint64_t bytes, const SourceLoc& loc);
  // "\n  in macro Foo called from a.pov:12:3" lines, innermost first, for the
  // sources open now (and `extra`, a source being opened, when given).
  std::string call_chain(const Source* extra = nullptr) const;
  // `e` with `chain` appended to its message (the location kept).
  static Error with_chain(const Error& e, const std::string& chain);
  void rewind_pushback();  // tokens read ahead go back to their source
  Token skip_inactive(const SourceLoc& from, bool stop_at_else, bool stop_at_case);
  void call_macro(const MacroDef& m, const SourceLoc& loc);

  // ---- directives (pov_directives.cpp) ----
  void directive(const Token& t);
  void directive_declare(const Token& t, bool local);
  void directive_if(const Token& t, bool defined_test, bool negate);
  void directive_else(const Token& t);
  void directive_end(const Token& t);
  void directive_while(const Token& t);
  void directive_for(const Token& t);
  void directive_switch(const Token& t);
  void directive_break(const Token& t);
  void directive_macro(const Token& t);
  void directive_default(const Token& t);
  void directive_fileio(const Token& t);  // #fopen, #fclose, #read, #write (pov_fileio.cpp)
  bool is_open_file(const std::string& handle) const;
  void skip_braced_paren();  // consumes through the ')' matching a consumed '('

  bool defined_test();
  std::string message_text();

  // ---- expressions ----
  Value parse_conditional(bool in_vector);
  Value parse_or(bool in_vector);
  Value parse_and(bool in_vector);
  Value parse_relation(bool in_vector);
  Value parse_sum(bool in_vector);
  Value parse_product(bool in_vector);
  Value parse_unary(bool in_vector);
  Value parse_postfix(Value v);
  Value parse_primary();
  Value parse_color_body(const Token& first);
  Value parse_identifier_value(const Token& t);
  Value parse_array_decl(const SourceLoc& loc);
  bool try_function(const Token& t, Value& out);
  // ---- user functions and splines (pov_function_parse.cpp) ----
  Value parse_function_decl(const Token& kw);
  FnNode parse_fn_expr(FnScope& sc);
  FnNode parse_fn_or(FnScope& sc);
  FnNode parse_fn_and(FnScope& sc);
  FnNode parse_fn_relation(FnScope& sc);
  FnNode parse_fn_sum(FnScope& sc);
  FnNode parse_fn_product(FnScope& sc);
  FnNode parse_fn_unary(FnScope& sc);
  FnNode parse_fn_primary(FnScope& sc);
  Value call_function(const Token& name, const FunctionDef& f);
  Value parse_spline_decl(const Token& kw);
  Value call_spline(const Token& name, const SplineDef& s);
  // ---- object queries (pov_object_queries.cpp) ----
  // trace(), inside(), min_extent(), max_extent(), vturbulence().
  bool try_object_query(const Token& t, Value& out);
  const ObjectProbe& probe_for(const std::shared_ptr<const PovObject>& o, const SourceLoc& loc);
  Value numeric(const Value& v, const SourceLoc& loc) const;
  Value to_string_value(const Value& v, const SourceLoc& loc) const;
  double next_rand(int stream, const SourceLoc& loc);

  // ---- scene ----
  void parse_statement(const Token& t);
  void parse_global_settings();
  void parse_radiosity_settings(const Token& keyword);  // pov_radiosity.cpp
  void parse_background();
  void parse_object_body(PovObject& o, const Token& keyword);
  bool try_object_modifier(PovObject& o, const Token& t);
  void parse_mesh_body(PovObject& o);
  void parse_mesh2_body(PovObject& o);
  // pov_shapes.cpp: the bodies of polygon, prism, lathe, sor, superellipsoid,
  // blob and height_field (after the '{'), and the object lists of
  // clipped_by/bounded_by.
  void parse_polygon_body(PovObject& o);
  void parse_prism_body(PovObject& o);
  void parse_lathe_body(PovObject& o);
  void parse_sor_body(PovObject& o);
  void parse_superellipsoid_body(PovObject& o);
  void parse_blob_body(PovObject& o);
  void parse_height_field_body(PovObject& o);
  void parse_clip_or_bound(PovObject& o, const Token& keyword);
  void apply_transform(PovObject& o, const Transform& t);
  // A copy of a declared object (object { Name }, looks_like { Name }), its
  // whole tree counted against the budget first: a union that holds itself
  // twice doubles with every #declare.
  PovObject copy_declared_object(const PovObject& declared, const SourceLoc& loc);
  // Moves the lights an object carries (and its children's) into the scene.
  void collect_lights(PovObject& o);
  MaterialDesc& material_of(PovObject& o);
  ObjectDesc flatten(const PovObject& o, std::map<const MeshDesc*, int>& meshes, SceneDesc& into);
  SceneDesc finish_scene();

  PovOptions opts_;
  std::vector<Source> sources_;
  std::vector<Token> pushback_;
  std::vector<Control> controls_;
  std::vector<std::map<std::string, Value>> scopes_;
  // Per scope: macro parameters passed a bare identifier, by reference (name -> caller's name).
  std::vector<std::map<std::string, std::string>> scope_refs_;
  std::map<std::pair<const TokenList*, size_t>, long> loop_counts_;
  std::map<std::string, std::shared_ptr<PovFile>> files_;  // open #fopen handles
  // Render-ready copies of objects that trace()/inside() asked about.
  std::map<const PovObject*, std::pair<std::shared_ptr<const PovObject>, std::shared_ptr<ObjectProbe>>> probes_;
  std::set<std::string> warned_;
  std::vector<uint32_t> rand_streams_;
  int macro_depth_ = 0;
  bool chain_added_ = false;
  int nesting_ = 0;
  uint64_t tokens_read_ = 0;
  std::vector<std::string> read_files_;
  uint64_t scene_bytes_ = 0;  // scene data held (arrays, objects, meshes), roughly
  Token last_;  // the last token read (for end-of-input errors)
  Token end_token_;  // what peek_raw() returns at the end of the input

  SceneDesc scene_;
  std::vector<PovObject> objects_;
  MaterialDesc default_material_;
  bool camera_seen_ = false;
  bool gamma_seen_ = false;
  double version_ = 3.7;
  int number_of_waves_ = 10;

  friend struct NestingGuard;
};

// Pattern words and modifiers Lucent does not render yet (pov_materials.cpp).
const std::set<std::string>& unsupported_pattern_words();

// Moves a light by a transform (its axes as directions).
void transform_light(LightDesc& l, const Transform& t);

// Counts nesting of expressions and blocks; throws past kMaxNesting.
struct NestingGuard {
  NestingGuard(Parser& p, const SourceLoc& loc);
  ~NestingGuard() { --p_.nesting_; }
  Parser& p_;
};

}  // namespace lucent::pov
