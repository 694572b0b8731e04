// The memory a run will need, estimated before anything is allocated (initial_conditions.hpp:
// estimated_particles, check_memory).
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "relsph/solver/errors.hpp"
#include "relsph/solver/initial_conditions.hpp"
#include "relsph/solver/radial_inflow.hpp"

namespace relsph::solver {

double estimated_particles(const Scene& scene, long count) {
  if (scene.dimension == 1) return static_cast<double>(count);
  // The Michel inflow's shells (radial_inflow.hpp) are counted exactly.
  if (scene.initial.type == "michel") return michel_shells(scene, count).particles();
  const Domain dom = domain_at_resolution(scene, count);
  // Lattice rows per unit length: count along x, times the lattice's rows across (hexagonal and
  // close-packed rows lie closer than a); equal-nu Riemann lattices: the denser state counts.
  const double f = scene.initial.lattice == "hexagonal" ? std::sqrt(3.0) / 2.0
                   : scene.initial.lattice == "close_packed"
                       ? std::sqrt(3.0) / 2.0 * std::sqrt(2.0 / 3.0)
                       : 1.0;
  double n = 1.0 / f;
  for (int d = 0; d < scene.dimension; ++d)
    n *= dom.axis[static_cast<std::size_t>(d)].length() * static_cast<double>(count);
  if (scene.initial.type == "riemann" && scene.initial.placement == "equal_nu") {
    n *= std::max(1.0, scene.initial.right.N / scene.initial.left.N);
  }
  return n;
}

namespace {
// The memory this process may use: the physical memory, or less under a cgroup (v2 or v1) limit.
double usable_memory_bytes() {
  const long pages = sysconf(_SC_PHYS_PAGES);
  const long page = sysconf(_SC_PAGE_SIZE);
  double have =
      pages > 0 && page > 0 ? static_cast<double>(pages) * static_cast<double>(page) : 0.0;
  for (const char* file :
       {"/sys/fs/cgroup/memory.max", "/sys/fs/cgroup/memory/memory.limit_in_bytes"}) {
    std::ifstream in(file);
    double limit = 0.0;
    if (in >> limit && limit > 0.0 && (have == 0.0 || limit < have))
      have = limit;  // "max" fails to read
  }
  return have;
}
}  // namespace

void check_memory(const Scene& scene, long count) {
  // Bytes per real particle with its ghosts and neighbour lists, as measured (maximum resident
  // size over particles): 1.0 kB in 2-D (sine_advection_2d at 5e5 particles), 2.0 kB in 3-D
  // (shocktube_mild_3d at 4.4e4, a thin periodic box, so many ghosts); 1-D well below 600 B.
  const double per_particle = scene.dimension == 1 ? 600.0 : scene.dimension == 2 ? 1200.0 : 2000.0;
  const double particles = estimated_particles(scene, count);
  const double need = particles * per_particle;
  const double have = usable_memory_bytes();
  if (!(need <= 0.8 * have) && have > 0.0) {
    std::ostringstream msg;
    msg << scene.origin << ": ";
    if (count == scene.initial.particles) {
      msg << "key 'initial.particles' = " << count;
    } else {
      msg << "resolution " << count << " (--particles = " << count << ", or a [verify] ladder)";
    }
    msg << ": needs about " << need / 1e9 << " GB (" << particles
        << " particles), more than 80 % of the " << have / 1e9
        << " GB this machine offers; choose a lower resolution (--particles or initial.particles)";
    throw InputError(msg.str());
  }
}

}  // namespace relsph::solver
