#include "relsph/solver/scene.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <numbers>
#include <optional>
#include <sstream>
#include <system_error>

#include "relsph/solver/errors.hpp"
#include "scene_internal.hpp"

namespace relsph::solver {

namespace {

using namespace scene_detail;

Scene build_scene(toml::table root, const std::string& origin,
                  const std::vector<std::string>& overrides) {
  for (const auto& o : overrides) {
    // The base is resolved when the file is read, before any override.
    if (o.rfind("scene.base=", 0) == 0 || o.rfind("scene.based_on=", 0) == 0)
      throw InputError(origin + ": override '" + o +
                       "': a scene's base is part of its file and cannot be overridden");
    apply_override(root, o, origin, scene_schema());
  }
  validate(root, scene_schema(), "", origin);
  const Reader r(root, origin);
  Scene s;
  s.origin = origin;
  s.name = r.string("scene.name", "");
  require(!s.name.empty(), r, "scene.name", "is required");
  s.description = r.string("scene.description", "");
  s.source = r.string("provenance.source", "");

  s.dimension = static_cast<int>(r.integer("physics.dimension", 1));
  require(s.dimension >= 1 && s.dimension <= 3, r, "physics.dimension", "must be 1, 2 or 3");
  s.eos = r.choice("physics.eos", "ideal", {"ideal", "taub-mathews"});
  s.gamma = r.fraction("physics.gamma", 5.0 / 3.0);
  require(s.gamma > 1.0 && s.gamma <= 2.0, r, "physics.gamma", "must satisfy 1 < Gamma <= 2");
  s.kernel = r.choice("physics.kernel", "m4", {"m4", "wendland-c2", "wendland-c4"});
  s.eta = r.number("physics.eta", 1.5);
  require(s.eta >= 1.0 && s.eta <= 3.0, r, "physics.eta", "must lie in [1, 3]");
  s.grad_h = r.boolean("physics.grad_h", true);
  s.gradient = r.choice("physics.gradient", "kernel", {"kernel", "integral"});

  read_dissipation(s, r);

  s.integrator = r.choice("time.integrator", "rk3", {"euler", "rk2", "rk3", "leapfrog"});
  s.courant_speed = r.choice("time.courant_speed", "lab", {"lab", "flow"});
  if (r.find("time.block_levels")) {
    const long levels = r.integer("time.block_levels", 0);
    require(levels >= -1 && levels <= 20, r, "time.block_levels",
            "must lie in [0, 20] (or -1: one step for all particles)");
    require(
        levels == -1 || s.integrator == "leapfrog", r, "time.block_levels",
        "individual time steps need time.integrator = 'leapfrog' (it is '" + s.integrator + "')");
    s.block_levels = static_cast<int>(levels);
  }
  s.cfl = r.number("time.cfl", 0.3);
  require(s.cfl > 0.0 && s.cfl <= 4.0, r, "time.cfl", "must lie in (0, 4]");
  if (r.find("time.block_cfl")) {
    require(r.find("time.block_levels") != nullptr, r, "time.block_cfl", "needs time.block_levels");
    s.block_cfl = r.number("time.block_cfl", s.cfl);
    require(s.block_cfl > 0.0 && s.block_cfl <= s.cfl, r, "time.block_cfl",
            "must lie in (0, time.cfl]");
  }
  s.t_end = r.required_number("time.t_end");
  require(s.t_end > 0.0 && std::isfinite(s.t_end), r, "time.t_end", "must be finite and > 0");
  s.snapshots = r.numbers("time.snapshots");
  for (double t : s.snapshots) {
    require(t > 0.0 && t < s.t_end, r, "time.snapshots", "times must lie in (0, t_end)");
  }
  s.max_steps = r.integer("time.max_steps", s.max_steps);
  require(s.max_steps > 0, r, "time.max_steps", "must be > 0");

  // Axes beyond the dimension must not be given; each axis has [min, max] and its two faces.
  const std::vector<std::string> boundaries{"open", "periodic", "wall", "frozen"};
  const char* axis_names[3][4] = {{"xmin", "xmax", "left", "right"},
                                  {"ymin", "ymax", "bottom", "top"},
                                  {"zmin", "zmax", "back", "front"}};
  for (int k_axis = 0; k_axis < 3; ++k_axis) {
    const auto key = [&](int k) { return std::string("domain.") + axis_names[k_axis][k]; };
    Axis& ax = s.domain.axis[static_cast<std::size_t>(k_axis)];
    if (k_axis >= s.dimension) {
      for (int k = 0; k < 4; ++k)
        require(!r.find(key(k)), r, key(k),
                "is given, but physics.dimension = " + std::to_string(s.dimension));
      continue;
    }
    ax.min = r.number(key(0), 0.0);
    ax.max = r.number(key(1), 1.0);
    require(std::isfinite(ax.min), r, key(0), "must be finite");
    require(std::isfinite(ax.max) && ax.max > ax.min, r, key(1),
            std::string("must be finite and exceed domain.") + axis_names[k_axis][0]);
    ax.lower = parse_boundary(r.choice(key(2), "open", boundaries));
    ax.upper = parse_boundary(r.choice(key(3), "open", boundaries));
    require((ax.lower == BoundaryKind::Periodic) == (ax.upper == BoundaryKind::Periodic), r, key(3),
            std::string("periodic boundaries come in pairs (") + axis_names[k_axis][2] + " and " +
                axis_names[k_axis][3] + ")");
  }
  s.frozen_supports = r.number("domain.frozen_supports", 2.0);
  require(s.frozen_supports > 0.0, r, "domain.frozen_supports", "must be > 0");

  // The spherical zones of a radial flow (geometry.hpp, RadialZones).
  RadialZones& zones = s.domain.zones;
  zones.inner = r.number("domain.inner_radius", 0.0);
  zones.outer = r.number("domain.outer_radius", zones.outer);
  zones.absorb = r.number("domain.absorb_radius", 0.0);
  require(zones.inner >= 0.0 && std::isfinite(zones.inner), r, "domain.inner_radius",
          "must be finite and >= 0");
  require(zones.outer > zones.inner, r, "domain.outer_radius", "must exceed domain.inner_radius");
  require(zones.absorb == 0.0 || (zones.absorb > 0.0 && zones.absorb < zones.inner), r,
          "domain.absorb_radius",
          "must be 0 or lie in (0, domain.inner_radius) (particles are removed inside the inner "
          "driven layer)");

  read_initial(s, r);
  read_metric(s, r);
  for (const char* k : {"domain.inner_radius", "domain.outer_radius", "domain.absorb_radius"}) {
    require(!r.find(k) || s.initial.type == "michel", r, k,
            "drives the particles beyond it with a stationary radial state: needs initial.type = "
            "'michel'");
  }
  s.line = profile_line(s, r);
  InitialState& in = s.initial;
  if (in.type == "riemann" && !in.waves.empty()) {
    // Left state on [0, x0), right state on [x0, period): interfaces at s = x0 and s = 0.
    in.x0 = r.number("initial.x0", 0.5 * (s.line.min + s.line.max));
    require(in.x0 > s.line.min && in.x0 < s.line.max, r, "initial.x0",
            "must lie inside the profile line [0, period) of initial.waves");
  }
  // [verify] is opaque here (its schema is the harness's): a reference that is not a string is
  // left for that schema to name.
  if (const toml::node* ref = r.find("verify.reference"); ref && ref->is_string())
    s.reference = r.string("verify.reference", "");

  std::ostringstream text;
  text << root;
  s.text = text.str();
  s.table_ = std::make_shared<const toml::table>(std::move(root));
  return s;
}

}  // namespace

namespace {

// The TOML of a scene text, or an InputError naming the origin, line and column.
toml::table parse_toml(const std::string& text, const std::string& origin) {
  try {
    return toml::parse(text, origin);
  } catch (const toml::parse_error& e) {
    std::ostringstream msg;
    msg << origin << ":" << e.source().begin.line << ":" << e.source().begin.column << ": "
        << e.description();
    // The offending line itself, which names the key and the value.
    std::istringstream lines(text);
    std::string line;
    for (std::size_t k = 0; k < e.source().begin.line && std::getline(lines, line); ++k) {
    }
    if (e.source().begin.line > 0 && !line.empty()) msg << " (in: " << line << ")";
    throw InputError(msg.str());
  }
}

std::string read_text(const std::filesystem::path& file, const std::string& why) {
  std::ifstream in(file);
  if (!in) throw InputError("cannot read " + why + " '" + file.string() + "'");
  std::stringstream buf;
  buf << in.rdbuf();
  return buf.str();
}

// `over` onto `base`: tables merge key by key, everything else (values, arrays, arrays of
// tables such as [[verify.max_L1]]) replaces the base's.
void merge_into(toml::table& base, const toml::table& over) {
  for (const auto& [key, node] : over) {
    toml::table* inner = base[key].as_table();
    if (inner && node.is_table()) {
      merge_into(*inner, *node.as_table());
    } else {
      base.insert_or_assign(key, node);
    }
  }
}

// A scene file with its [scene] base resolved: the base scene (a path relative to this file's
// directory, itself possibly based on another) with this file's tables merged over it. The
// resolved table keeps the chain as scene.based_on (provenance) and not `base`.
toml::table resolve_scene_file(const std::filesystem::path& file, int depth) {
  toml::table root = parse_toml(read_text(file, "scene file"), file.string());
  // Each file is checked on its own, so that an error names the file that holds it.
  schema::validate(root, scene_detail::scene_schema(), "", file.string());
  const toml::node* base = root["scene"]["base"].node();
  if (!base) return root;
  const std::optional<std::string> name = base->value<std::string>();
  const std::string where = file.string() + ": key 'scene.base'";
  if (!name || name->empty()) throw InputError(where + " must be a file name (a string)");
  if (depth >= 8) throw InputError(where + " = '" + *name + "': more than 8 bases deep (a cycle?)");
  if (!root["scene"]["name"].node())
    throw InputError(where + " = '" + *name + "': a scene with a base needs its own scene.name");
  const std::filesystem::path base_file = file.parent_path() / *name;
  if (!std::filesystem::is_regular_file(base_file))
    throw InputError(where + " = '" + *name + "': no such file " + base_file.string());
  toml::table merged = resolve_scene_file(base_file, depth + 1);
  root["scene"].as_table()->erase("base");
  const std::string chain = merged["scene"]["based_on"].value_or(std::string());
  merge_into(merged, root);
  // The chain as each file names its base (paths relative to the naming file).
  merged["scene"].as_table()->insert_or_assign("based_on",
                                               *name + (chain.empty() ? "" : " <- " + chain));
  return merged;
}

}  // namespace

Scene parse_scene(const std::string& text, const std::string& origin,
                  const std::vector<std::string>& overrides) {
  toml::table root = parse_toml(text, origin);
  if (root["scene"]["base"].node())
    throw InputError(origin + ": key 'scene.base' names a file: load the scene from its file");
  return build_scene(std::move(root), origin, overrides);
}

Scene load_scene(const std::filesystem::path& file, const std::vector<std::string>& overrides) {
  Scene s = build_scene(resolve_scene_file(file, 0), file.string(), overrides);
  s.file = file;
  return s;
}

}  // namespace relsph::solver
