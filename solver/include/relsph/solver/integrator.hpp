#pragma once
// Strong-stability-preserving explicit Runge–Kutta schemes in Shu–Osher form (SPEC.md §2,
// "Integrator: choose"): stage k computes U_k = a_k U^n + b_k (U_{k-1} + dt L(U_{k-1})).
// Each stage is a convex combination of forward-Euler steps, each of which conserves
// sum nu S and sum nu eps exactly, so the scheme does too. The kick-drift-kick leapfrog (one
// force evaluation per step) is not a Runge–Kutta scheme; Simulation::leapfrog_step has it.
#include <array>
#include <stdexcept>
#include <string>

#include "relsph/solver/errors.hpp"

namespace relsph::solver {

struct RungeKutta {
  std::string name;
  int stages = 1;
  std::array<double, 3> a{};  ///< weight of U^n
  std::array<double, 3> b{};  ///< weight of the Euler step from the previous stage
};

/// Whether time.integrator names the leapfrog (Simulation::leapfrog_step); the other names are
/// the Runge–Kutta schemes below.
inline bool is_leapfrog(const std::string& name) { return name == "leapfrog"; }

inline RungeKutta make_runge_kutta(const std::string& name) {
  if (name == "euler") return {"euler", 1, {0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}};
  if (name == "rk2") return {"rk2", 2, {0.0, 0.5, 0.0}, {1.0, 0.5, 0.0}};
  if (name == "rk3") return {"rk3", 3, {0.0, 0.75, 1.0 / 3.0}, {1.0, 0.25, 2.0 / 3.0}};
  throw InputError("unknown integrator '" + name +
                   "' (known: euler, rk2, rk3; the leapfrog is for SPH particles only)");
}

}  // namespace relsph::solver
