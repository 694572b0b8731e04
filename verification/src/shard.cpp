// Sharded verification (shard.hpp): the shard manifest and the merge of shards.
#include "relsph/verification/shard.hpp"

#include <algorithm>
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>
#include <thread>

#include "relsph/solver/errors.hpp"
#include "relsph/solver/scene.hpp"
#include "relsph/verification/profiles.hpp"

namespace relsph::verification {

namespace fs = std::filesystem;
using nlohmann::json;
using solver::InputError;

namespace {

constexpr const char* kFormat = "relsph-shard-1";

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream buf;
  buf << in.rdbuf();
  return buf.str();
}

std::string shard_name(const json& m) {
  return std::to_string(m.at("shard").get<int>()) + "/" + std::to_string(m.at("of").get<int>());
}

struct Shard {
  fs::path dir;
  fs::path file;
  json manifest;
};

Shard read_shard(const fs::path& dir) {
  Shard s{dir, dir / "shard.json", json()};
  if (!fs::is_regular_file(s.file)) {
    throw InputError(s.file.string() + ": no such file (" + dir.string() +
                     " is not a directory written by relsph verify --shard I/N)");
  }
  try {
    s.manifest = json::parse(read_text(s.file));
    if (s.manifest.value("format", "") != kFormat) {
      throw InputError(s.file.string() + ": key 'format' is not '" + kFormat + "'");
    }
    for (const char* key :
         {"shard", "of", "tier", "binary", "scenes", "total_jobs", "runs", "scene_dir"}) {
      if (!s.manifest.contains(key))
        throw InputError(s.file.string() + ": key '" + key + "' is missing");
    }
    const int index = s.manifest["shard"].get<int>();
    const int count = s.manifest["of"].get<int>();
    if (!(count >= 1 && index >= 1 && index <= count)) {
      throw InputError(s.file.string() + ": key 'shard' = " + shard_name(s.manifest) +
                       " is not a shard I/N with 1 <= I <= N");
    }
  } catch (const json::exception& e) {
    throw InputError(s.file.string() + ": not a shard manifest (" + e.what() + ")");
  }
  return s;
}

// The same value of `key` in every shard, or an error naming both files.
void require_same(const std::vector<Shard>& shards, const std::string& key,
                  const std::string& what) {
  for (const Shard& s : shards) {
    if (s.manifest[key] != shards.front().manifest[key]) {
      throw InputError(s.file.string() + ": key '" + key + "' = " + s.manifest[key].dump() +
                       " differs from " + shards.front().file.string() + " (" +
                       shards.front().manifest[key].dump() + "): " + what);
    }
  }
}

}  // namespace

ShardSpec parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  const auto whole = [](const std::string& t, int& out) {
    if (t.empty() || t.size() > 6 ||
        !std::all_of(t.begin(), t.end(), [](char c) { return c >= '0' && c <= '9'; })) {
      return false;
    }
    out = std::stoi(t);
    return true;
  };
  ShardSpec s;
  if (slash == std::string::npos || !whole(text.substr(0, slash), s.index) ||
      !whole(text.substr(slash + 1), s.count) || s.count < 1 || s.index < 1 || s.index > s.count) {
    throw InputError("--shard: expected I/N with 1 <= I <= N (e.g. 1/2), got '" + text + "'");
  }
  return s;
}

void check_merged(const MergeSources& sources, const std::string& scene, long particles) {
  if (!sources.runs.count({scene, particles})) {
    throw InputError("relsph report --merge: no shard ran " + scene + " at resolution " +
                     std::to_string(particles));
  }
}

int write_shard_manifest(const HarnessOptions& options,
                         const std::map<std::string, std::string>& scene_hashes,
                         std::size_t total_jobs, const std::vector<ShardRun>& runs,
                         const json& scaling, double wall_seconds,
                         const std::string& git_revision) {
  json m;
  m["format"] = kFormat;
  m["shard"] = options.shard_index;
  m["of"] = options.shard_count;
  m["tier"] = options.tier;
  m["binary"] = binary_hash();
  m["git_revision"] = git_revision;
#ifdef RELSPH_BUILD_TYPE
  m["build_type"] = RELSPH_BUILD_TYPE;
#endif
  m["scene_dir"] = fs::absolute(options.scene_dir).lexically_normal().string();
  m["baseline"] =
      options.baseline.empty() ? "" : fs::absolute(options.baseline).lexically_normal().string();
  m["scenes"] = scene_hashes;
  m["scaling_scenes"] = options.scaling_scenes;
  m["total_jobs"] = total_jobs;
  m["cores"] = std::thread::hardware_concurrency();
  m["wall_seconds"] = wall_seconds;
  json list = json::array();
  int failed = 0;
  for (const ShardRun& r : runs) {
    json j{{"scene", r.scene},
           {"particles", r.particles},
           {"dir", r.dir.lexically_relative(options.report_dir).generic_string()},
           {"cached", r.cached}};
    if (!r.error.empty()) {
      j["error"] = r.error;
      ++failed;
      std::cerr << "FAILED " << r.scene << ": run with " << r.particles
                << " particles failed: " << r.error << '\n';
    }
    list.push_back(j);
  }
  m["runs"] = list;
  m["scaling"] = scaling;
  write_text_atomically(options.report_dir / "shard.json", m.dump(2) + "\n");
  std::cerr << "relsph verify: shard " << options.shard_index << "/" << options.shard_count << ": "
            << runs.size() << " of " << total_jobs << " run(s)"
            << (failed ? ", " + std::to_string(failed) + " failed" : "")
            << "; merge the shards with relsph report --merge DIR... --report OUT ("
            << (options.report_dir / "shard.json").string() << ")\n";
  return failed ? 1 : 0;
}

int merge_shards(const MergeOptions& options) {
  if (options.shard_dirs.empty()) throw InputError("--merge: no shard directories given");
  std::vector<Shard> shards;
  for (const fs::path& d : options.shard_dirs) shards.push_back(read_shard(d));

  // One set of shards: the same count, tier, binary and scene files.
  require_same(shards, "of", "the shards split the tier into different numbers of parts");
  require_same(shards, "tier", "the shards ran different tiers");
  require_same(shards, "binary", "the shards were run by different relsph binaries");
  require_same(shards, "scenes", "the shards ran different scene files (names or contents)");
  require_same(shards, "total_jobs", "the shards split different job lists");
  require_same(shards, "scaling_scenes", "the shards measured the cost of different scenes");
  const json& first = shards.front().manifest;
  if (first["binary"].get<std::string>() != binary_hash()) {
    throw InputError(shards.front().file.string() + ": key 'binary' = " + first["binary"].dump() +
                     ": the shards were run by another relsph binary than this one (" +
                     binary_hash() + "); merge with the binary that ran them");
  }
  // Every shard exactly once.
  const int count = first["of"].get<int>();
  std::map<int, fs::path> seen;
  for (const Shard& s : shards) {
    const int i = s.manifest["shard"].get<int>();
    if (seen.count(i)) {
      throw InputError(s.file.string() + ": key 'shard' = " + shard_name(s.manifest) + ": shard " +
                       shard_name(s.manifest) + " is also " + (seen[i] / "shard.json").string() +
                       " (overlapping shards)");
    }
    seen[i] = s.dir;
  }
  for (int i = 1; i <= count; ++i) {
    if (!seen.count(i)) {
      throw InputError("--merge: shard " + std::to_string(i) + "/" + std::to_string(count) +
                       " is missing (given: " + std::to_string(shards.size()) + " of " +
                       std::to_string(count) + ")");
    }
  }
  // Every job once.
  auto sources = std::make_shared<MergeSources>();
  std::map<std::pair<std::string, long>, fs::path> ran_by;
  for (const Shard& s : shards) {
    for (const json& r : s.manifest["runs"]) {
      ShardRun run{r.at("scene").get<std::string>(), r.at("particles").get<long>(),
                   s.dir / r.at("dir").get<std::string>(), r.value("cached", false),
                   r.value("error", "")};
      const std::pair<std::string, long> key{run.scene, run.particles};
      if (ran_by.count(key)) {
        throw InputError(s.file.string() + ": key 'runs': " + run.scene + " at " +
                         std::to_string(run.particles) + " was also run by " +
                         (ran_by[key] / "shard.json").string() + " (overlapping shards)");
      }
      ran_by[key] = s.dir;
      sources->runs[key] = run;
    }
    if (s.manifest["shard"].get<int>() == 1 && s.manifest.contains("scaling"))
      sources->scaling = s.manifest["scaling"];
  }
  if (sources->runs.size() != first["total_jobs"].get<std::size_t>()) {
    throw InputError(shards.front().file.string() + ": key 'total_jobs' = " +
                     first["total_jobs"].dump() + ": the " + std::to_string(shards.size()) +
                     " shards hold " + std::to_string(sources->runs.size()) + " runs");
  }

  // The scene files must be the ones the shards ran.
  const fs::path scene_dir = options.scene_dir.empty()
                                 ? fs::path(first["scene_dir"].get<std::string>())
                                 : options.scene_dir;
  if (!fs::is_directory(scene_dir)) {
    throw InputError("scene directory '" + scene_dir.string() + "' (of " +
                     shards.front().file.string() + ") does not exist");
  }
  std::map<std::string, std::pair<fs::path, std::string>> here;
  for (const auto& e : fs::directory_iterator(scene_dir)) {
    if (e.path().extension() != ".toml") continue;
    const solver::Scene scene = solver::load_scene(e.path());
    here[scene.name] = {e.path(), fnv1a_hex(scene.text)};
  }
  std::vector<std::string> names;
  for (const auto& [name, hash] : first["scenes"].items()) {
    names.push_back(name);
    const auto it = here.find(name);
    if (it == here.end()) {
      throw InputError(shards.front().file.string() + ": key 'scenes': scene '" + name +
                       "' is not in " + scene_dir.string());
    }
    if (it->second.second != hash.get<std::string>()) {
      throw InputError(it->second.first.string() +
                       ": differs from the scene file the shards ran (hash " + it->second.second +
                       ", " + shards.front().file.string() + ": " + hash.get<std::string>() + ")");
    }
  }

  HarnessOptions h;
  h.tier = first["tier"].get<std::string>();
  h.scenes = names;
  h.scene_dir = scene_dir;
  h.report_dir = options.report_dir;
  h.baseline = !options.baseline.empty() ? options.baseline : fs::path(first.value("baseline", ""));
  h.python = options.python;
  h.report_script = options.report_script;
  h.report = options.report;
  h.progress = options.progress;
  h.bless = options.bless;
  h.jobs = 1;
  h.merge = sources;
  std::cerr << "relsph report: merging " << shards.size() << " shard(s) of " << h.tier << " tier, "
            << sources->runs.size() << " run(s)\n";
  return run_harness(h);
}

}  // namespace relsph::verification
