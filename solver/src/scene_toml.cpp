// The schema validator and overrides (toml_schema.hpp).
#include <charconv>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "relsph/solver/errors.hpp"
#include "relsph/solver/toml_schema.hpp"

namespace relsph::solver::schema {

namespace {

const char* kind_name(Kind k) {
  switch (k) {
    case Kind::Number:
      return "a number";
    case Kind::Integer:
      return "an integer";
    case Kind::String:
      return "a string";
    case Kind::Boolean:
      return "true or false";
    case Kind::NumberOrFraction:
      return "a number or a fraction string like \"5/3\"";
    case Kind::NumberArray:
      return "an array of numbers";
    case Kind::IntegerArray:
      return "an array of integers";
    case Kind::StringArray:
      return "an array of strings";
    case Kind::Table:
      return "a table";
    case Kind::TableArray:
      return "an array of tables";
    case Kind::Opaque:
      return "a table";
  }
  return "?";
}

bool matches(const toml::node& node, Kind kind) {
  const auto all = [&](auto pred) {
    const toml::array* a = node.as_array();
    if (!a) return false;
    for (const auto& e : *a) {
      if (!pred(e)) return false;
    }
    return true;
  };
  switch (kind) {
    case Kind::Number:
      return node.is_number();
    case Kind::Integer:
      return node.is_integer();
    case Kind::String:
      return node.is_string();
    case Kind::Boolean:
      return node.is_boolean();
    case Kind::NumberOrFraction:
      return node.is_number() || node.is_string();
    case Kind::NumberArray:
      return all([](const toml::node& e) { return e.is_number(); });
    case Kind::IntegerArray:
      return all([](const toml::node& e) { return e.is_integer(); });
    case Kind::StringArray:
      return all([](const toml::node& e) { return e.is_string(); });
    case Kind::Table:
      return node.is_table();
    case Kind::TableArray:
      return node.is_array_of_tables();
    case Kind::Opaque:
      return node.is_table();
  }
  return false;
}

// NaN and infinities are valid TOML but no scene key takes them: tables are checked key by key.
bool finite_numbers(const toml::node& node) {
  if (const auto* f = node.as_floating_point()) return std::isfinite(f->get());
  if (const toml::array* a = node.as_array()) {
    for (const auto& e : *a) {
      if (!e.is_table() && !finite_numbers(e)) return false;
    }
  }
  return true;
}

const Key* schema_key(const Schema& schema, const std::vector<std::string>& path) {
  const Schema* s = &schema;
  const Key* key = nullptr;
  for (std::size_t i = 0; i < path.size(); ++i) {
    const auto it = s->find(path[i]);
    if (it == s->end()) return nullptr;
    key = &it->second;
    if (key->kind == Kind::Opaque) return key;  // its own schema checks the rest
    if (i + 1 < path.size()) {
      if (key->kind != Kind::Table) return nullptr;
      s = key->sub.get();
    }
  }
  return key;
}

}  // namespace

std::string render(const toml::node& node) {
  std::ostringstream s;
  if (node.is_table()) {
    s << "{...}";
  } else if (auto a = node.as_array()) {
    s << *a;
  } else {
    if (const auto* f = node.as_floating_point()) {
      // The shortest text that reads back as the same double (0.7, not 0.69999999999999996).
      char buf[32];
      const auto end = std::to_chars(buf, buf + sizeof buf, f->get()).ptr;
      s << std::string_view(buf, static_cast<std::size_t>(end - buf));
    } else {
      node.visit([&](auto&& v) { s << v; });
    }
  }
  return s.str();
}

void validate(const toml::table& t, const Schema& schema, const std::string& prefix,
              const std::string& origin) {
  for (const auto& [k, node] : t) {
    const std::string key =
        prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
    const auto it = schema.find(std::string(k.str()));
    if (it == schema.end()) {
      std::string known;
      for (const auto& [name, spec] : schema) known += (known.empty() ? "" : ", ") + name;
      throw InputError(origin + ": unknown key '" + key + "' = " + render(node) +
                       " (known here: " + known + ")");
    }
    if (!matches(node, it->second.kind)) {
      throw InputError(origin + ": key '" + key + "' = " + render(node) + " must be " +
                       kind_name(it->second.kind));
    }
    if (!finite_numbers(node)) {
      throw InputError(origin + ": key '" + key + "' = " + render(node) +
                       ": must be finite (NaN and infinities are not scene values)");
    }
    if (it->second.kind == Kind::Table) {
      validate(*node.as_table(), *it->second.sub, key, origin);
    } else if (it->second.kind == Kind::TableArray) {
      for (const auto& e : *node.as_array()) validate(*e.as_table(), *it->second.sub, key, origin);
    }
  }
}

// "section.key=value": the value is read as TOML (numbers, booleans, quoted strings, arrays)
// or, failing that, as a bare string.
void apply_override(toml::table& root, const std::string& spec, const std::string& origin,
                    const Schema& schema) {
  const auto eq = spec.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw InputError(origin + ": override '" + spec + "' is not of the form section.key=value");
  }
  const std::string path_text = spec.substr(0, eq);
  const std::string value_text = spec.substr(eq + 1);
  std::vector<std::string> path;
  std::stringstream ss(path_text);
  for (std::string part; std::getline(ss, part, '.');) path.push_back(part);
  if (path.size() < 2 || schema_key(schema, path) == nullptr) {
    throw InputError(origin + ": override of unknown key '" + path_text + "' = " + value_text);
  }
  toml::table parsed;
  try {
    parsed = toml::parse("value = " + value_text);
  } catch (const toml::parse_error&) {
    parsed = toml::table{{"value", value_text}};
  }
  toml::table* t = &root;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    toml::node* child = t->get(path[i]);
    if (!child) {
      t->insert(path[i], toml::table{});
      child = t->get(path[i]);
    }
    if (!child->is_table()) {
      throw InputError(origin + ": override '" + path_text + "': '" + path[i] + "' is not a table");
    }
    t = child->as_table();
  }
  t->insert_or_assign(path.back(), *parsed.get("value"));
}

}  // namespace relsph::solver::schema
