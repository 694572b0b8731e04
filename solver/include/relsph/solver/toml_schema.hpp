#pragma once
// A schema of TOML keys and its validator: every key a table may hold, with its kind. The scene
// reader checks a scene file against the solver's schema (scene_schema.cpp); a section that
// belongs to another component is Opaque there (any table), and that component checks it against
// its own schema (the harness's [verify], verification/src/verify_schema.cpp). Every error names
// the file, the key and the value.
#include <toml++/toml.h>

#include <map>
#include <memory>
#include <string>

namespace relsph::solver::schema {

enum class Kind {
  Number,
  Integer,
  String,
  Boolean,
  NumberOrFraction,
  NumberArray,
  IntegerArray,
  StringArray,
  Table,
  TableArray,
  Opaque  ///< a table whose keys another schema checks
};

struct Key;
using Schema = std::map<std::string, Key>;
struct Key {
  Kind kind;
  std::shared_ptr<Schema> sub;  // for Table / TableArray
};

inline Key number() { return {Kind::Number, nullptr}; }
inline Key integer() { return {Kind::Integer, nullptr}; }
inline Key string() { return {Kind::String, nullptr}; }
inline Key boolean() { return {Kind::Boolean, nullptr}; }
inline Key table(Schema s) { return {Kind::Table, std::make_shared<Schema>(std::move(s))}; }
inline Key table_array(Schema s) {
  return {Kind::TableArray, std::make_shared<Schema>(std::move(s))};
}
inline Key opaque() { return {Kind::Opaque, nullptr}; }

/// A node as the file spells it, for error messages.
std::string render(const toml::node& node);

/// Refuses a key the schema does not know, a value of the wrong kind, NaN and infinities
/// (InputError: "origin: unknown key 'prefix.key' = value (known here: ...)" and the like).
void validate(const toml::table& t, const Schema& schema, const std::string& prefix,
              const std::string& origin);

/// Applies "section.key=value" to root (the value read as TOML, or else as a bare string); the
/// key must be in the schema (anywhere under an Opaque section: its own schema checks it later).
void apply_override(toml::table& root, const std::string& spec, const std::string& origin,
                    const Schema& schema);

}  // namespace relsph::solver::schema
