// A metric policy that declares itself curved but gives no components must not compile into a
// physics configuration (metric.hpp, MetricPolicy). ctest compiles this file twice: as it is
// (must fail) and with -DRELSPH_CONTROL (a complete metric, must succeed), so the failure is the
// metric's and not a missing include.
#include "relsph/solver/physics.hpp"

namespace relsph::solver {
#ifdef RELSPH_CONTROL
using TestedMetric = GaugeWave;
#else
using TestedMetric = IncompleteMetric;
#endif
template struct Physics<1, CubicSpline, IdealGasEos, NoDissipation, true, TestedMetric>;
}  // namespace relsph::solver

int main() { return 0; }
