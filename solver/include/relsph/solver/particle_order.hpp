#pragma once
// The storage order of the real particles. In 1-D they stay in increasing x, so that output and
// norms see them in order. In 2-D/3-D they are re-ordered along a Morton curve every
// kMortonInterval steps, so that neighbours are near in memory. Reordering goes through the
// field registry (particles.hpp) with member buffers and an in-place sort, so it allocates
// nothing after warm-up.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <numeric>
#include <type_traits>
#include <vector>

#include "relsph/solver/particles.hpp"
#include "relsph/solver/space_filling.hpp"

namespace relsph::solver {

template <int D>
class ParticleOrder {
 public:
  static constexpr long kMortonInterval = 8;

  /// Removes the real particles whose `keep` entry is 0, keeping the order of the others: every
  /// permuted field of the registry, and every field `more(f)` gives (of the real particles'
  /// size), shrinks to the particles kept (ghosts are made anew at the next stage). Returns how
  /// many were removed.
  template <class MoreFields>
  std::size_t remove(ParticleSet<D>& p, const std::vector<std::uint8_t>& keep, MoreFields&& more) {
    const std::size_t nr = p.n_real;
    perm_.clear();
    for (std::size_t i = 0; i < nr; ++i)
      if (keep[i]) perm_.push_back(i);
    const std::size_t kept = perm_.size();
    if (kept == nr) return 0;
    const auto apply = [&](auto& field) {
      if (field.size() < nr) return;
      for (std::size_t i = 0; i < kept; ++i) field[i] = field[perm_[i]];  // perm_[i] >= i
      field.resize(kept);
    };
    p.for_each_field([&](const FieldInfo& info, auto& field) {
      if (info.permuted) apply(field);
    });
    more(apply);
    p.n_real = kept;
    p.resize(kept, !p.omega.empty(), !p.K.empty());
    return nr - kept;
  }

  /// Re-orders the real particles of p if they are out of order (1-D, ties broken by index) or
  /// at every kMortonInterval-th step (2-D/3-D; `step` is the step count, and a step is sorted
  /// once). Every permuted field of the registry follows, and `more(permute)` lets the caller
  /// permute further per-particle vectors of double, Vec<D>, int64 or uint8 (the switch's
  /// history, the leapfrog's rates, the block schedule) with the same permutation. Returns whether
  /// it re-ordered.
  template <class MoreFields>
  bool sort(ParticleSet<D>& p, long step, MoreFields&& more) {
    const std::size_t nr = p.n_real;
    if constexpr (D > 1) {
      if (step % kMortonInterval != 0 || step == sorted_at_) return false;
      sorted_at_ = step;
      morton_order(p.x, nr, perm_, morton_keys_);
    } else {
      bool sorted = true;
      for (std::size_t i = 1; i < nr && sorted; ++i) sorted = p.x[i - 1][0] <= p.x[i][0];
      if (sorted) return false;
      perm_.resize(nr);
      std::iota(perm_.begin(), perm_.end(), std::size_t{0});
      std::sort(perm_.begin(), perm_.end(), [&](std::size_t a, std::size_t b) {
        return p.x[a][0] < p.x[b][0] || (p.x[a][0] == p.x[b][0] && a < b);
      });
    }
    const auto apply = [&](auto& field, auto& scratch) {
      if (field.size() < nr) return;
      scratch.assign(field.begin(), field.begin() + static_cast<long>(nr));
      for (std::size_t i = 0; i < nr; ++i) field[i] = scratch[perm_[i]];
    };
    p.for_each_field([&](const FieldInfo& info, auto& field) {
      if (!info.permuted) return;
      using T = typename std::decay_t<decltype(field)>::value_type;
      if constexpr (std::is_same_v<T, Vec<D>>) {
        apply(field, scratch_vec_);
      } else if constexpr (std::is_same_v<T, double>) {
        apply(field, scratch_real_);
      } else if constexpr (std::is_same_v<T, std::int64_t>) {
        apply(field, scratch_id_);
      } else {
        apply(field, scratch_flag_);
      }
    });
    more([&](auto& field) {
      using T = typename std::decay_t<decltype(field)>::value_type;
      if constexpr (std::is_same_v<T, Vec<D>>) {
        apply(field, scratch_vec_);
      } else if constexpr (std::is_same_v<T, std::int64_t>) {
        apply(field, scratch_id_);
      } else if constexpr (std::is_same_v<T, std::uint8_t>) {
        apply(field, scratch_flag_);
      } else {
        static_assert(std::is_same_v<T, double>, "more(): fields of Vec<D>, double, int64, uint8");
        apply(field, scratch_real_);
      }
    });
    return true;
  }

 private:
  std::vector<std::size_t> perm_;
  std::vector<std::uint64_t> morton_keys_;
  long sorted_at_ = -1;
  std::vector<Vec<D>> scratch_vec_;
  std::vector<double> scratch_real_;
  std::vector<std::int64_t> scratch_id_;
  std::vector<std::uint8_t> scratch_flag_;
};

}  // namespace relsph::solver
