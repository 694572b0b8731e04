#pragma once
// The compile-time physics configuration: dimension, kernel, EOS, dissipation and grad-h
// choices, and the metric. One Simulation is instantiated per supported combination
// (dispatch.cpp lists them).
#include "relsph/solver/dissipation.hpp"
#include "relsph/solver/eos.hpp"
#include "relsph/solver/kernels.hpp"
#include "relsph/solver/metric.hpp"

namespace relsph::solver {

template <int Dim, template <int> class KernelT, class EosT, class DissipationT, bool GradH,
          class MetricT = Minkowski>
struct Physics {
  static_assert(Dim >= 1 && Dim <= 3, "dimension must be 1, 2 or 3");
  static_assert(MetricPolicy<MetricT>,
                "this metric is curved but does not provide its components g_mu_nu(t, x, y, z) "
                "(MetricPolicy, metric.hpp): no source terms, no curved-space run");
  static constexpr int D = Dim;
  using Kernel = KernelT<Dim>;
  using Eos = EosT;
  using Dissipation = DissipationT;
  using Metric = MetricT;
  static constexpr bool grad_h = GradH;
};

}  // namespace relsph::solver
