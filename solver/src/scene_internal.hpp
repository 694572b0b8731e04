#pragma once
// Internal to the scene reader (scene*.cpp): the scene's schema (toml_schema.hpp has the schema
// types, the validator and the "section.key=value" overrides), and typed access that names the
// file, key and value in every error.
#include <toml++/toml.h>

#include <charconv>
#include <cmath>
#include <map>
#include <memory>
#include <string>
#include <system_error>
#include <vector>

#include "relsph/solver/errors.hpp"
#include "relsph/solver/scene.hpp"
#include "relsph/solver/toml_schema.hpp"

namespace relsph::solver::scene_detail {

using schema::boolean;
using schema::integer;
using schema::Key;
using schema::Kind;
using schema::number;
using schema::opaque;
using schema::Schema;
using schema::string;
using schema::table;
using schema::table_array;

/// Every key a scene file may hold (scene_schema.cpp).
const Schema& scene_schema();

using schema::apply_override;
using schema::render;
using schema::validate;

class Reader {
 public:
  Reader(const toml::table& root, std::string origin) : root_(root), origin_(std::move(origin)) {}

  const toml::node* find(const std::string& path) const { return root_.at_path(path).node(); }
  [[noreturn]] void fail(const std::string& path, const std::string& why) const {
    const toml::node* n = find(path);
    throw InputError(origin_ + ": key '" + path + "'" + (n ? " = " + render(*n) : "") + ": " + why);
  }
  double number(const std::string& path, double fallback) const {
    const toml::node* n = find(path);
    return n ? n->value<double>().value() : fallback;
  }
  double required_number(const std::string& path) const {
    if (!find(path)) fail(path, "is required");
    return number(path, 0.0);
  }
  long integer(const std::string& path, long fallback) const {
    const toml::node* n = find(path);
    return n ? static_cast<long>(n->value<std::int64_t>().value()) : fallback;
  }
  std::string string(const std::string& path, const std::string& fallback) const {
    const toml::node* n = find(path);
    return n ? std::string(n->value<std::string>().value()) : fallback;
  }
  bool boolean(const std::string& path, bool fallback) const {
    const toml::node* n = find(path);
    return n ? n->value<bool>().value() : fallback;
  }
  std::string choice(const std::string& path, const std::string& fallback,
                     const std::vector<std::string>& allowed) const {
    const std::string v = string(path, fallback);
    for (const auto& a : allowed) {
      if (v == a) return v;
    }
    std::string list;
    for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
    fail(path, "must be one of " + list);
  }
  double fraction(const std::string& path, double fallback) const {
    const toml::node* n = find(path);
    if (!n) return fallback;
    if (n->is_number()) return n->value<double>().value();
    // "a" or "a/b" with a and b finite numbers written out in full (no trailing text).
    const std::string text(n->value<std::string>().value());
    const auto whole = [&](const std::string& part, double& out) {
      const char* begin = part.data();
      const char* end = begin + part.size();
      const auto [ptr, ec] = std::from_chars(begin, end, out);
      return !part.empty() && ec == std::errc() && ptr == end && std::isfinite(out);
    };
    const auto slash = text.find('/');
    double num = 0.0;
    double den = 1.0;
    const bool ok = slash == std::string::npos
                        ? whole(text, num)
                        : whole(text.substr(0, slash), num) && whole(text.substr(slash + 1), den);
    if (!ok) fail(path, "is not a number or a fraction of two finite numbers like \"5/3\"");
    if (den == 0.0) fail(path, "divides by zero");
    return num / den;
  }
  std::vector<double> numbers(const std::string& path) const {
    std::vector<double> out;
    if (const toml::node* n = find(path)) {
      for (const auto& e : *n->as_array()) out.push_back(e.value<double>().value());
    }
    return out;
  }

 private:
  const toml::table& root_;
  std::string origin_;
};

inline void require(bool ok, const Reader& r, const std::string& path, const std::string& why) {
  if (!ok) r.fail(path, why);
}

/// Reads [dissipation] into s (scene_dissipation.cpp).
void read_dissipation(Scene& s, const Reader& r);

/// Reads [initial] into s.initial, after [physics], [time] and [domain] (scene_initial.cpp).
void read_initial(Scene& s, const Reader& r);

/// The line of the 1-D profile, once [initial] and [metric] are read (scene_initial.cpp).
ProfileLine profile_line(const Scene& s, const Reader& r);

/// Reads [metric] into s.metric and checks it against the rest of the scene (scene_metric.cpp).
void read_metric(Scene& s, const Reader& r);

}  // namespace relsph::solver::scene_detail
