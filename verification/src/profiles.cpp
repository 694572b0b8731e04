// The profile files of the report (profiles.hpp).
#include "relsph/verification/profiles.hpp"

#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "relsph/solver/errors.hpp"

namespace relsph::verification {

namespace fs = std::filesystem;

void write_text_atomically(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  fs::path tmp = path;
  tmp += ".partial";
  {
    std::ofstream out(tmp, std::ios::binary);
    out << text;
    if (!out) throw solver::InputError("cannot write '" + tmp.string() + "'");
  }
  fs::rename(tmp, path);
}

void write_profile(const fs::path& path, const solver::ParticleTable& t,
                   const std::vector<double>& transverse, const Reference* ref, double time) {
  std::ostringstream out;
  out << "x,N,n,v,P,u,K,frozen,transverse,ref_N,ref_n,ref_v,ref_P\n" << std::setprecision(12);
  const auto d = static_cast<std::size_t>(t.dimension);
  for (std::size_t i = 0; i < t.count; ++i) {
    const double x = t.x[i * d];
    out << x << ',' << t.N[i] << ',' << t.n[i] << ',' << t.v[i * d] << ',' << t.P[i] << ','
        << t.u[i] << ',' << (t.K.empty() ? 0.0 : t.K[i]) << ',' << int(t.frozen[i]) << ','
        << (transverse.empty() ? 0.0 : transverse[i]);
    if (ref) {
      const SampledState s = ref->at(x, time);
      out << ',' << s.N() << ',' << s.rho << ',' << s.vx << ',' << s.p;
    } else {
      out << ",,,,";
    }
    out << '\n';
  }
  write_text_atomically(path, out.str());
}

void write_point_profile(const fs::path& path, const solver::ParticleTable& t,
                         const PointReference& ref, double time) {
  std::ostringstream out;
  const auto d = static_cast<std::size_t>(t.dimension);
  out << "x,y" << (d == 3 ? ",z" : "") << ",r,N,n,v,P,u,K,frozen,ref_N,ref_n,ref_v,ref_P\n"
      << std::setprecision(12);
  for (std::size_t i = 0; i < t.count; ++i) {
    double v2 = 0.0;
    for (std::size_t k = 0; k < d; ++k) {
      out << t.x[i * d + k] << ',';
      v2 += t.v[i * d + k] * t.v[i * d + k];
    }
    const PointSample s = ref.at(&t.x[i * d], t.dimension, time);
    const double vr = std::sqrt(s.v[0] * s.v[0] + s.v[1] * s.v[1] + s.v[2] * s.v[2]);
    // r: the distance that the reference's regions measure (about a moving hole, in its frame).
    out << ref.radius(&t.x[i * d], t.dimension, time) << ',' << t.N[i] << ',' << t.n[i] << ','
        << std::sqrt(v2) << ',' << t.P[i] << ',' << t.u[i] << ',' << (t.K.empty() ? 0.0 : t.K[i])
        << ',' << int(t.frozen[i]) << ',' << s.N() << ',' << s.rho << ',' << vr << ',' << s.p
        << '\n';
  }
  write_text_atomically(path, out.str());
}

void write_reference_profile(const fs::path& path, const Reference& ref, double xmin, double xmax,
                             double time) {
  std::ostringstream out;
  out << "x,N,n,v,P\n" << std::setprecision(12);
  const int points = 4000;
  for (int i = 0; i < points; ++i) {
    const double x = xmin + (i + 0.5) * (xmax - xmin) / points;
    const SampledState s = ref.at(x, time);
    out << x << ',' << s.N() << ',' << s.rho << ',' << s.vx << ',' << s.p << '\n';
  }
  write_text_atomically(path, out.str());
}

}  // namespace relsph::verification
