#include "relsph/solver/output.hpp"

#include <hdf5.h>

#include <string>
#include <system_error>
#include <type_traits>

#include "relsph/solver/errors.hpp"

namespace relsph::solver {

namespace {

// Owns an HDF5 identifier and closes it with the matching function.
class Handle {
 public:
  Handle(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
  ~Handle() {
    if (id_ >= 0) close_(id_);
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  hid_t get() const { return id_; }
  bool ok() const { return id_ >= 0; }

 private:
  hid_t id_;
  herr_t (*close_)(hid_t);
};

template <class T>
hid_t hdf5_type() {
  if constexpr (std::is_same_v<T, double>) return H5T_NATIVE_DOUBLE;
  if constexpr (std::is_same_v<T, std::uint8_t>) return H5T_NATIVE_UINT8;
  if constexpr (std::is_same_v<T, std::int64_t>) return H5T_NATIVE_INT64;
}

void check(herr_t status, const std::string& what) {
  if (status < 0) throw NumericalError("HDF5: " + what + " failed");
}

template <class T>
void write_dataset(hid_t group, const char* name, const std::vector<T>& data, std::size_t rows,
                   std::size_t cols, hid_t type, bool matrix = false) {
  const hsize_t dims[2] = {rows, cols};
  Handle space(H5Screate_simple(matrix ? 2 : 1, dims, nullptr), H5Sclose);
  Handle set(H5Dcreate2(group, name, type, space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
             H5Dclose);
  if (!set.ok()) throw NumericalError(std::string("HDF5: cannot create dataset ") + name);
  if (rows * cols > 0) {
    check(H5Dwrite(set.get(), type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()),
          std::string("writing ") + name);
  }
}

void write_attribute(hid_t obj, const char* name, double value) {
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  Handle attr(H5Acreate2(obj, name, H5T_NATIVE_DOUBLE, space.get(), H5P_DEFAULT, H5P_DEFAULT),
              H5Aclose);
  check(H5Awrite(attr.get(), H5T_NATIVE_DOUBLE, &value), name);
}
void write_attribute(hid_t obj, const char* name, long value) {
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  Handle attr(H5Acreate2(obj, name, H5T_NATIVE_LONG, space.get(), H5P_DEFAULT, H5P_DEFAULT),
              H5Aclose);
  check(H5Awrite(attr.get(), H5T_NATIVE_LONG, &value), name);
}
void write_attribute(hid_t obj, const char* name, const std::string& value) {
  Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
  check(H5Tset_size(type.get(), value.empty() ? 1 : value.size()), "string type");
  check(H5Tset_cset(type.get(), H5T_CSET_UTF8), "string charset");
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  Handle attr(H5Acreate2(obj, name, type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  const std::string stored = value.empty() ? std::string(1, '\0') : value;
  check(H5Awrite(attr.get(), type.get(), stored.data()), name);
}

template <class T>
std::vector<T> read_dataset(hid_t group, const char* name, hid_t type) {
  Handle set(H5Dopen2(group, name, H5P_DEFAULT), H5Dclose);
  if (!set.ok()) return {};
  Handle space(H5Dget_space(set.get()), H5Sclose);
  const hssize_t count = H5Sget_simple_extent_npoints(space.get());
  std::vector<T> out(static_cast<std::size_t>(count));
  if (count > 0) check(H5Dread(set.get(), type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()), name);
  return out;
}

std::string read_string_attribute(hid_t obj, const char* name) {
  Handle attr(H5Aopen(obj, name, H5P_DEFAULT), H5Aclose);
  if (!attr.ok()) return {};
  Handle type(H5Aget_type(attr.get()), H5Tclose);
  std::string out(H5Tget_size(type.get()), '\0');
  check(H5Aread(attr.get(), type.get(), out.data()), name);
  while (!out.empty() && out.back() == '\0') out.pop_back();
  return out;
}

}  // namespace

void write_particles_hdf5(const std::filesystem::path& path, const ParticleTable& t,
                          const SnapshotAttributes& attributes) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (path.has_parent_path()) fs::create_directories(path.parent_path(), ec);
  fs::path tmp = path;
  tmp += ".partial";
  {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    Handle file(H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose);
    if (!file.ok()) throw InputError("cannot create HDF5 file '" + tmp.string() + "'");
    try {
      Handle group(H5Gcreate2(file.get(), "particles", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                   H5Gclose);
      const std::size_t n = t.count;
      const auto d = static_cast<std::size_t>(t.dimension);
      t.for_each_column([&](const char* name, const auto& column, bool vector) {
        using T = typename std::decay_t<decltype(column)>::value_type;
        if (std::string(name) == "K" && column.empty()) return;  // only with an evolving K
        write_dataset(group.get(), name, column, n, vector ? d : 1, hdf5_type<T>(), vector);
      });
      write_attribute(file.get(), "time", attributes.time);
      write_attribute(file.get(), "steps", attributes.steps);
      write_attribute(file.get(), "dimension", static_cast<long>(t.dimension));
      write_attribute(file.get(), "scene", attributes.scene);
      write_attribute(file.get(), "scene_name", attributes.scene_name);
      write_attribute(file.get(), "metric", attributes.metric);
      for (const auto& [key, value] : attributes.metric_parameters) {
        write_attribute(file.get(), ("metric." + key).c_str(), value);
      }
    } catch (...) {
      fs::remove(tmp, ec);
      throw;
    }
  }
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw InputError("cannot move '" + tmp.string() + "' to '" + path.string() + "'");
  }
}

ParticleTable read_particles_hdf5(const std::filesystem::path& path,
                                  SnapshotAttributes* attributes) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  Handle file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (!file.ok()) throw InputError("cannot open HDF5 file '" + path.string() + "'");
  Handle group(H5Gopen2(file.get(), "particles", H5P_DEFAULT), H5Gclose);
  if (!group.ok()) throw InputError("'" + path.string() + "' has no /particles group");
  ParticleTable t;
  t.for_each_column([&](const char* name, auto& column, bool) {
    using T = typename std::decay_t<decltype(column)>::value_type;
    column = read_dataset<T>(group.get(), name, hdf5_type<T>());
  });
  t.count = t.nu.size();
  t.dimension = t.count > 0 ? static_cast<int>(t.x.size() / t.count) : 1;
  if (attributes) {
    Handle a(H5Aopen(file.get(), "time", H5P_DEFAULT), H5Aclose);
    if (a.ok()) check(H5Aread(a.get(), H5T_NATIVE_DOUBLE, &attributes->time), "time");
    Handle s(H5Aopen(file.get(), "steps", H5P_DEFAULT), H5Aclose);
    if (s.ok()) check(H5Aread(s.get(), H5T_NATIVE_LONG, &attributes->steps), "steps");
    attributes->scene = read_string_attribute(file.get(), "scene");
    attributes->scene_name = read_string_attribute(file.get(), "scene_name");
    if (H5Aexists(file.get(), "metric") > 0)
      attributes->metric = read_string_attribute(file.get(), "metric");
    attributes->metric_parameters.clear();
    const auto collect = [](hid_t, const char* name, const H5A_info_t*, void* data) -> herr_t {
      const std::string key(name);
      if (key.rfind("metric.", 0) == 0)
        static_cast<std::vector<std::string>*>(data)->push_back(key);
      return 0;
    };
    std::vector<std::string> keys;
    hsize_t index = 0;
    check(H5Aiterate2(file.get(), H5_INDEX_NAME, H5_ITER_INC, &index, collect, &keys),
          "metric attributes");
    for (const auto& key : keys) {
      Handle attribute(H5Aopen(file.get(), key.c_str(), H5P_DEFAULT), H5Aclose);
      double value = 0.0;
      check(H5Aread(attribute.get(), H5T_NATIVE_DOUBLE, &value), key);
      attributes->metric_parameters.emplace_back(key.substr(7), value);
    }
  }
  return t;
}

}  // namespace relsph::solver
