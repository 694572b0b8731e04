#pragma once
// The 2-D/3-D neighbour backend: a k-d tree over all particles (real and ghost).
//
// Why a tree and not a cell list: smoothing lengths vary by 10^4 across a strong blast and by
// the cube root of the density ratio across every shock tube, so no single cell size fits; a
// tree adapts to the particle distribution, and each node stores the largest search radius
// below it, so the symmetric query |x_i - x_j| <= max(R_i, R_j) prunes exactly as well where h
// is large as where it is small (the scheme of Gadget and Phantom). Building it costs
// O(N log N) per stage (median splits along the widest extent, leaves of at most kLeafSize
// particles); a query costs O(log N + neighbours).
//
// Same traversal interface as the 1-D backend (neighbours.hpp): the density iteration gathers
// candidates into a per-thread buffer, the symmetric pair lists of the real particles are stored
// once per stage (compressed rows) and reused by the force, gradient and noise loops.
// Everything is deterministic: the lists do not depend on the thread count.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <numeric>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "relsph/solver/vector.hpp"

namespace relsph::solver {

template <int D>
class TreeNeighbours {
 public:
  /// A particle's candidates: a view of the calling thread's gather buffer.
  struct Candidates {
    const std::uint32_t* data = nullptr;
    const double* distance = nullptr;  ///< |x_i - x_j| of each candidate
    std::size_t size = 0;
  };
  static constexpr bool reuses_candidates = false;
  static constexpr std::size_t kLeafSize = 16;

  /// Builds the tree over particles [0, count) for up to `threads` concurrent queries.
  void build(const std::vector<Vec<D>>& x, std::size_t count, int threads = 1) {
    // From the identity each time, so that the tree (and the summation order) depends on the
    // positions only, not on earlier builds: a restart reproduces a run bitwise.
    perm_.resize(count);
    std::iota(perm_.begin(), perm_.end(), std::uint32_t{0});
    xp_.resize(count);
    // The node layout follows from the subtree sizes alone (node_count), so the two halves of a
    // split can be built concurrently into their own places: the same tree for any thread count.
    nodes_.assign(count > 0 ? node_count(static_cast<std::uint32_t>(count)) : 0, Node{});
    if (count > 0) {
#pragma omp parallel num_threads(std::max(1, threads))
#pragma omp single
      split(x, 0, static_cast<std::uint32_t>(count), 0, 0);
    }
    rank_.resize(count);
#pragma omp parallel for schedule(static) num_threads(std::max(1, threads))
    for (std::size_t k = 0; k < count; ++k) {
      xp_[k] = x[perm_[k]];
      rank_[perm_[k]] = static_cast<std::uint32_t>(k);
    }
    slots_.resize(static_cast<std::size_t>(std::max(1, threads)));
    lists_fresh_ = false;
  }

  std::size_t count() const { return perm_.size(); }

  /// Candidates of particle i within `radius` (exactly those with |x_i - x_j| <= radius), in
  /// the buffer of `slot` (the calling thread); `hint` is not needed by a tree.
  Candidates gather(std::size_t i, double radius, const Candidates& hint, int slot) const {
    (void)hint;
    Slot& out = slots_[static_cast<std::size_t>(slot)];
    out.index.clear();
    out.distance.clear();
    const Vec<D> xi = xp_[rank(i)];
    const double r2 = radius * radius;
    if (lists_fresh_ && i < listed_ && radius <= list_radius_[i]) {
      // The pair list of this stage covers the radius: no traversal.
      const std::uint32_t* row = row_begin(i);
      for (std::uint32_t k = 0; k < row_count_[i]; ++k) {
        const std::uint32_t j = row[k];
        const double d2 = (xp_[rank_[j]] - xi).squaredNorm();
        if (d2 <= r2) {
          out.index.push_back(j);
          out.distance.push_back(std::sqrt(d2));
        }
      }
      return {out.index.data(), out.distance.data(), out.index.size()};
    }
    visit([&](const Node& node) { return box_distance2(node, xi) <= r2; },
          [&](std::size_t k) {
            const double d2 = (xp_[k] - xi).squaredNorm();
            if (d2 <= r2) {
              out.index.push_back(perm_[k]);
              out.distance.push_back(std::sqrt(d2));
            }
          });
    return {out.index.data(), out.distance.data(), out.index.size()};
  }

  template <class F>
  void for_each(const Candidates& c, F&& f) const {
    for (std::size_t k = 0; k < c.size; ++k) f(static_cast<std::size_t>(c.data[k]));
  }
  /// f(j, |x_i - x_j|) for every candidate (the distances were taken by gather).
  template <class X, class F>
  void for_each_with_distance(const Candidates& c, const X& xi, F&& f) const {
    (void)xi;
    for (std::size_t k = 0; k < c.size; ++k) f(static_cast<std::size_t>(c.data[k]), c.distance[k]);
  }

  /// Stores, for particles [0, listed), every j with |x_i - x_j| <= max(R_i, R_j), R = radius.
  void build_symmetric(const std::vector<double>& radius, std::size_t listed, int threads = 1) {
    list_radius_.assign(radius.begin(), radius.begin() + static_cast<std::ptrdiff_t>(perm_.size()));
    listed_ = listed;
    // Largest radius below each node: the leaves in parallel, then the inner nodes from the
    // last to the first (depth-first order: children after parents).
    const int t_count = std::max(1, threads);
#pragma omp parallel for schedule(static) num_threads(t_count)
    for (std::size_t m = 0; m < nodes_.size(); ++m) {
      Node& node = nodes_[m];
      if (node.right != 0) continue;
      double r = 0.0;
      for (std::uint32_t k = node.begin; k < node.end; ++k) r = std::max(r, radius[perm_[k]]);
      node.rmax = r;
    }
    for (std::size_t m = nodes_.size(); m-- > 0;) {
      Node& node = nodes_[m];
      if (node.right != 0) node.rmax = std::max(nodes_[m + 1].rmax, nodes_[node.right].rmax);
    }
    // One traversal per leaf, not per particle: the leaf's box opens every node within the
    // largest radius of either side, and each listed particle of the leaf then takes, from
    // those candidates (in the same depth-first order as a traversal of its own would visit
    // them), the ones within max(R_i, R_j).
    leaves_.clear();
    for (std::size_t m = 0; m < nodes_.size(); ++m) {
      if (nodes_[m].right == 0) leaves_.push_back(static_cast<std::uint32_t>(m));
    }
    buffers_.resize(static_cast<std::size_t>(t_count));
    candidates_.resize(static_cast<std::size_t>(t_count));
    row_start_.resize(listed);
    row_thread_.resize(listed);
    row_count_.assign(listed, 0);
    const std::size_t n_leaves = leaves_.size();
    // Leaves are handed out in small chunks as threads come free (the work per leaf varies with
    // the density); each row goes to the buffer of the thread that made it, and its content
    // does not depend on which thread that was.
#pragma omp parallel num_threads(t_count)
    {
#ifdef _OPENMP
      const int t = omp_get_thread_num();
#else
      const int t = 0;
#endif
      std::vector<std::uint32_t>& buf = buffers_[static_cast<std::size_t>(t)];
      std::vector<std::uint32_t>& cand = candidates_[static_cast<std::size_t>(t)];
      buf.clear();
#pragma omp for schedule(dynamic, 16)
      for (std::size_t l = 0; l < n_leaves; ++l) {
        const Node& leaf = nodes_[leaves_[l]];
        double r_group = 0.0;
        bool any = false;
        for (std::uint32_t k = leaf.begin; k < leaf.end; ++k) {
          if (perm_[k] >= listed) continue;
          any = true;
          r_group = std::max(r_group, radius[perm_[k]]);
        }
        if (!any) continue;
        cand.clear();
        visit(
            [&](const Node& node) {
              const double r = std::max(r_group, node.rmax);
              return box_box_distance2(node, leaf) <= r * r;
            },
            [&](std::size_t k) { cand.push_back(static_cast<std::uint32_t>(k)); });
        for (std::uint32_t ki = leaf.begin; ki < leaf.end; ++ki) {
          const std::uint32_t i = perm_[ki];
          if (i >= listed) continue;
          const Vec<D> xi = xp_[ki];
          const double ri = radius[i];
          row_start_[i] = buf.size();
          row_thread_[i] = static_cast<std::uint32_t>(t);
          for (const std::uint32_t k : cand) {
            const std::uint32_t j = perm_[k];
            const double r = std::max(ri, radius[j]);
            if ((xp_[k] - xi).squaredNorm() <= r * r) buf.push_back(j);
          }
          row_count_[i] = static_cast<std::uint32_t>(buf.size() - row_start_[i]);
        }
      }
    }
    // The rows stay in the per-thread buffers where they were made (no copy, no second array).
    lists_fresh_ = true;
  }

  /// Whether the stored lists (built for the radii given to build_symmetric, at the current
  /// positions) contain every pair with |x_i - x_j| <= max(R_i, R_j) for these radii.
  bool lists_cover(const std::vector<double>& radius) const {
    if (!lists_fresh_) return false;
    for (std::size_t i = 0; i < perm_.size(); ++i) {
      if (radius[i] > list_radius_[i]) return false;
    }
    return true;
  }

  /// Drops the pairs with |x_i - x_j| > max(R_i, R_j) for smaller radii (lists_cover(radius)):
  /// the lists become exactly those build_symmetric(radius) would make, in the same order.
  void compact(const std::vector<double>& radius, int threads = 1) {
    // Each row shrinks in place: the kept entries move towards its start.
#pragma omp parallel for schedule(static) num_threads(threads)
    for (std::size_t i = 0; i < listed_; ++i) {
      const Vec<D> xi = xp_[rank_[i]];
      std::uint32_t* row = buffers_[row_thread_[i]].data() + row_start_[i];
      std::uint32_t kept = 0;
      for (std::uint32_t k = 0; k < row_count_[i]; ++k) {
        const std::uint32_t j = row[k];
        const double r = std::max(radius[i], radius[j]);
        if ((xp_[rank_[j]] - xi).squaredNorm() <= r * r) row[kept++] = j;
      }
      row_count_[i] = kept;
    }
    list_radius_.assign(radius.begin(), radius.begin() + static_cast<std::ptrdiff_t>(perm_.size()));
  }

  template <class F>
  void for_each_symmetric(std::size_t i, F&& f) const {
    const std::uint32_t* row = row_begin(i);
    for (std::uint32_t k = 0; k < row_count_[i]; ++k) f(static_cast<std::size_t>(row[k]));
  }
  /// Every j within `radius` of i, and possibly more (the symmetric list; the caller filters
  /// by distance). `radius` must not exceed i's radius of build_symmetric.
  template <class F>
  void for_each_within(std::size_t i, double radius, F&& f) const {
    (void)radius;
    for_each_symmetric(i, f);
  }

 private:
  struct Node {
    Vec<D> lo = Vec<D>::Zero();
    Vec<D> hi = Vec<D>::Zero();
    std::uint32_t begin = 0;
    std::uint32_t end = 0;
    std::uint32_t right = 0;  ///< index of the second child; 0 for a leaf (the first is next)
    double rmax = 0.0;
  };

  std::size_t rank(std::size_t i) const { return rank_[i]; }
  const std::uint32_t* row_begin(std::size_t i) const {
    return buffers_[row_thread_[i]].data() + row_start_[i];
  }

  /// Nodes of the subtree over n particles: a leaf at most kLeafSize, else the node and the
  /// subtrees of n/2 and n - n/2 (split's rule).
  static std::uint32_t node_count(std::uint32_t n) {
    if (n <= kLeafSize) return 1;
    return 1 + node_count(n / 2) + node_count(n - n / 2);
  }

  /// Builds the subtree of perm_[begin, end) into nodes_[me], its first child at me + 1, the
  /// second after the first's subtree. Large halves become OpenMP tasks (in a parallel region).
  void split(const std::vector<Vec<D>>& x, std::uint32_t begin, std::uint32_t end, std::size_t me,
             int depth) {
    Vec<D> lo = x[perm_[begin]];
    Vec<D> hi = lo;
    for (std::uint32_t k = begin + 1; k < end; ++k) {
      lo = lo.cwiseMin(x[perm_[k]]);
      hi = hi.cwiseMax(x[perm_[k]]);
    }
    nodes_[me].lo = lo;
    nodes_[me].hi = hi;
    nodes_[me].begin = begin;
    nodes_[me].end = end;
    if (end - begin <= kLeafSize) return;
    int axis = 0;
    (hi - lo).maxCoeff(&axis);
    const std::uint32_t mid = begin + (end - begin) / 2;
    std::nth_element(perm_.begin() + begin, perm_.begin() + mid, perm_.begin() + end,
                     [&](std::uint32_t a, std::uint32_t b) {
                       return x[a][axis] < x[b][axis] || (x[a][axis] == x[b][axis] && a < b);
                     });
    const std::size_t right = me + 1 + node_count(mid - begin);
    nodes_[me].right = static_cast<std::uint32_t>(right);
    if (depth < kTaskDepth && end - begin >= kTaskMinimum) {
#pragma omp task firstprivate(begin, mid, me, depth) shared(x)
      split(x, begin, mid, me + 1, depth + 1);
      split(x, mid, end, right, depth + 1);
#pragma omp taskwait
    } else {
      split(x, begin, mid, me + 1, depth + 1);
      split(x, mid, end, right, depth + 1);
    }
  }
  static constexpr int kTaskDepth = 6;                 ///< up to 64 concurrent subtrees
  static constexpr std::uint32_t kTaskMinimum = 8192;  ///< smaller subtrees are built in place

  static double box_box_distance2(const Node& a, const Node& b) {
    double d2 = 0.0;
    for (int d = 0; d < D; ++d) {
      const double below = a.lo[d] - b.hi[d];
      const double above = b.lo[d] - a.hi[d];
      const double e = below > 0.0 ? below : (above > 0.0 ? above : 0.0);
      d2 += e * e;
    }
    return d2;
  }

  static double box_distance2(const Node& node, const Vec<D>& p) {
    double d2 = 0.0;
    for (int d = 0; d < D; ++d) {
      const double below = node.lo[d] - p[d];
      const double above = p[d] - node.hi[d];
      const double e = below > 0.0 ? below : (above > 0.0 ? above : 0.0);
      d2 += e * e;
    }
    return d2;
  }

  // Depth-first traversal: descend where `open(node)`, call `leaf(k)` for each sorted position.
  template <class Open, class Leaf>
  void visit(Open&& open, Leaf&& leaf) const {
    if (nodes_.empty()) return;
    std::uint32_t stack[128];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
      const Node& node = nodes_[stack[--top]];
      if (!open(node)) continue;
      if (node.right == 0) {
        for (std::uint32_t k = node.begin; k < node.end; ++k) leaf(k);
      } else {
        stack[top++] = node.right;
        stack[top++] = static_cast<std::uint32_t>(&node - nodes_.data()) + 1;
      }
    }
  }

  std::vector<std::uint32_t> perm_;  ///< sorted position -> particle
  std::vector<std::uint32_t> rank_;  ///< particle -> sorted position
  std::vector<Vec<D>> xp_;           ///< positions in sorted order
  std::vector<Node> nodes_;
  struct Slot {
    std::vector<std::uint32_t> index;
    std::vector<double> distance;
  };
  mutable std::vector<Slot> slots_;                  ///< per-thread gather buffers
  std::vector<std::vector<std::uint32_t>> buffers_;  ///< per-thread list buffers
  std::vector<double> list_radius_;  ///< the radius each particle's list was made for
  std::size_t listed_ = 0;
  bool lists_fresh_ = false;           ///< lists belong to the positions of the last build()
  std::vector<std::uint32_t> leaves_;  ///< leaf nodes in depth-first order
  std::vector<std::vector<std::uint32_t>> candidates_;  ///< per-thread candidates of a leaf
  std::vector<std::size_t> row_start_;                  ///< where a particle's row is in its buffer
  std::vector<std::uint32_t> row_thread_;               ///< which thread's buffer holds it
  std::vector<std::uint32_t> row_count_;
};

}  // namespace relsph::solver
