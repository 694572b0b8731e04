#pragma once
// The schedule of individual (block) time steps for the leapfrog (time.block_levels;
// simulation.hpp, block_leapfrog_step). Time runs in cycles: a cycle [t0, t0 + Delta] is divided
// into 2^kMaxRung ticks, and a particle on rung r takes steps of Delta 2^-r, which begin and
// end on ticks that are multiples of 2^(kMaxRung - r), so every step of a finer rung nests in
// one of each coarser rung and the cycle ends with every particle synchronised. At a tick the
// particles whose step ends there are active: they take their last half kick, and start a new
// step on a rung chosen from their own limits, no coarser than the tick allows (a step may only
// start on a tick of its own rung's grid) and no coarser than kRungGap rungs below any
// neighbour's (the limiter of Saitoh & Makino 2009, ApJ 697, L99: a particle must not sleep
// through the arrival of a shock). A neighbour that is too coarse for a new active particle is
// woken: its step is cut short at the next tick of the grid kRungGap rungs coarser than the
// active one (the last kick then corrects the half kick of the longer step that it took).
//
// Ticks are integers and times are formed as t0 + Delta (tick / 2^kMaxRung), so a whole-cycle
// step is exactly Delta and the time arithmetic is the same whatever the rungs.
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "relsph/solver/errors.hpp"

namespace relsph::solver {

class BlockSchedule {
 public:
  using Tick = std::int64_t;
  /// Ticks per cycle 2^kMaxRung: rungs beyond time.block_levels remain for the steps that the
  /// admissibility limit or a rejection shortens.
  static constexpr int kMaxRung = 40;
  /// The limiter: a particle's rung is at least its neighbours' less kRungGap (steps at most
  /// 2^kRungGap times a neighbour's).
  static constexpr int kRungGap = 1;
  static constexpr Tick kCycleTicks = Tick{1} << kMaxRung;
  /// 2^-kMaxRung (exact): a tick count times it is exact, so durations round once.
  static constexpr double kTickScale = 1.0 / static_cast<double>(kCycleTicks);

  /// A new cycle [t0, t0 + delta] for n particles, every one on rung 0 from tick 0.
  void start_cycle(double t0, double delta, std::size_t n) {
    if (!(delta > 0.0) || !std::isfinite(delta))
      throw std::logic_error("BlockSchedule::start_cycle: the cycle needs a finite length > 0");
    t0_ = t0;
    delta_ = delta;
    now_ = 0;
    rung_.assign(n, 0);
    start_.assign(n, 0);
    end_.assign(n, kCycleTicks);
    kick_dt_.assign(n, delta);
  }

  double cycle_start() const { return t0_; }
  double cycle_length() const { return delta_; }
  Tick now() const { return now_; }
  bool cycle_done() const { return now_ == kCycleTicks; }

  static Tick ticks_of_rung(int rung) { return Tick{1} << (kMaxRung - rung); }
  /// The duration of `ticks` ticks (exact for a whole cycle: Delta).
  double duration(Tick ticks) const { return delta_ * (static_cast<double>(ticks) * kTickScale); }
  double time_of(Tick tick) const { return t0_ + duration(tick); }
  double step_of_rung(int rung) const {
    return delta_ * (static_cast<double>(ticks_of_rung(rung)) * kTickScale);
  }

  /// The finest rung whose step does not exceed dt (0 if dt >= Delta). Throws NumericalError
  /// when even the finest rung is too long.
  int rung_for(double dt) const {
    if (std::isnan(dt)) throw NumericalError("block time steps: a particle's step limit is NaN");
    if (!(dt < delta_)) return 0;
    // frexp: delta/dt = f 2^e with f in [1/2, 1), so 2^(e-1) <= delta/dt < 2^e; then at most a
    // step either way for the rounding of the quotient.
    int e = 0;
    std::frexp(delta_ / dt, &e);
    int r = std::clamp(e - 1, 0, kMaxRung + 1);
    while (r > 0 && step_of_rung(r - 1) <= dt) --r;
    while (r <= kMaxRung && step_of_rung(r) > dt) ++r;
    if (r > kMaxRung) {
      std::ostringstream msg;
      msg << "block time steps: a particle needs dt = " << dt << ", below the finest rung ("
          << step_of_rung(kMaxRung) << ") of the cycle of length " << delta_;
      throw NumericalError(msg.str());
    }
    return r;
  }
  /// The coarsest rung on whose grid `tick` lies (a step may start there).
  static int coarsest_rung_at(Tick tick) {
    if (tick == 0) return 0;
    const int zeros = std::countr_zero(static_cast<std::uint64_t>(tick));
    return std::max(0, kMaxRung - zeros);
  }
  /// The first tick after `tick` on the grid of `rung`.
  static Tick next_on_grid(Tick tick, int rung) {
    const Tick step = ticks_of_rung(rung);
    return (tick / step + 1) * step;
  }

  /// The tick of the next event: the earliest end of a step.
  Tick next_event() const {
    Tick t = kCycleTicks;
    for (Tick e : end_) t = std::min(t, e);
    return t;
  }
  void advance_to(Tick tick) { now_ = tick; }

  int rung(std::size_t i) const { return static_cast<int>(rung_[i]); }
  Tick step_start(std::size_t i) const { return start_[i]; }
  Tick step_end(std::size_t i) const { return end_[i]; }
  /// The step length the particle's first half kick assumed (longer than the step taken if it
  /// was woken).
  double kick_dt(std::size_t i) const { return kick_dt_[i]; }
  /// The time from the start of particle i's step to `tick`.
  double elapsed(std::size_t i, Tick tick) const { return duration(tick - start_[i]); }

  /// Particle i starts a step on `rung` at the present tick (which must lie on the rung's grid).
  void begin_step(std::size_t i, int rung) {
    if (rung < coarsest_rung_at(now_) || rung > kMaxRung)
      throw std::logic_error("BlockSchedule::begin_step: the rung does not fit the tick");
    rung_[i] = rung;
    start_[i] = now_;
    end_[i] = now_ + ticks_of_rung(rung);
    kick_dt_[i] = step_of_rung(rung);
  }
  /// Cuts particle i's step short for a neighbour now on `neighbour_rung`: it ends at the next
  /// tick of the grid kRungGap rungs coarser than the neighbour's, if that is earlier. Returns
  /// whether the step was cut.
  bool wake(std::size_t i, int neighbour_rung) {
    const int r = std::max(0, neighbour_rung - kRungGap);
    if (rung_[i] >= r) return false;
    const Tick end = next_on_grid(now_, r);
    if (end >= end_[i]) return false;
    end_[i] = end;
    return true;
  }

  /// Calls f on each per-particle field (for re-ordering with the particles).
  template <class F>
  void for_each_field(F&& f) {
    f(rung_);
    f(start_);
    f(end_);
    f(kick_dt_);
  }

 private:
  double t0_ = 0.0;
  double delta_ = 0.0;
  Tick now_ = 0;
  std::vector<std::int64_t> rung_;
  std::vector<std::int64_t> start_;
  std::vector<std::int64_t> end_;
  std::vector<double> kick_dt_;
};

}  // namespace relsph::solver
