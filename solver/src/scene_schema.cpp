// The schema of a scene file: every section and key, with its kind (scene_internal.hpp).
#include "scene_internal.hpp"

namespace relsph::solver::scene_detail {

const Schema& scene_schema() {
  static const Schema schema = [] {
    const Schema side{{"N", number()},
                      {"P", number()},
                      {"v", number()},
                      {"vt", number()},
                      {"perturbation_amplitude", number()},
                      {"perturbation_wavenumber", number()}};
    Schema s;
    s["scene"] = table({{"name", string()},
                        {"description", string()},
                        {"base", string()},
                        {"based_on", string()}});
    s["provenance"] = table({{"source", string()}, {"notes", string()}});
    s["physics"] = table({{"dimension", integer()},
                          {"eos", string()},
                          {"gamma", {Kind::NumberOrFraction, nullptr}},
                          {"kernel", string()},
                          {"eta", number()},
                          {"grad_h", boolean()},
                          {"gradient", string()}});
    s["dissipation"] = table({{"scheme", string()},
                              {"K", number()},
                              {"K_min", number()},
                              {"K_max", number()},
                              {"K_initial", number()},
                              {"decay", number()},
                              {"A_shock", number()},
                              {"A_noise", number()},
                              {"noise_floor", number()},
                              {"shock_floor", number()},
                              {"noise_trigger", boolean()},
                              {"shock_trigger", boolean()},
                              {"entropy_trigger", boolean()},
                              {"entropy_rate_low", number()},
                              {"entropy_rate_high", number()},
                              {"indicator", string()},
                              {"energy", string()},
                              {"reconstruction", string()},
                              {"reconstruction_mach", number()}});
    s["time"] = table({{"integrator", string()},
                       {"block_levels", integer()},
                       {"block_cfl", number()},
                       {"courant_speed", string()},
                       {"cfl", number()},
                       {"t_end", number()},
                       {"dt", number()},
                       {"snapshots", {Kind::NumberArray, nullptr}},
                       {"max_steps", integer()}});
    s["domain"] = table({{"xmin", number()},
                         {"xmax", number()},
                         {"left", string()},
                         {"right", string()},
                         {"ymin", number()},
                         {"ymax", number()},
                         {"bottom", string()},
                         {"top", string()},
                         {"zmin", number()},
                         {"zmax", number()},
                         {"back", string()},
                         {"front", string()},
                         {"frozen_supports", number()},
                         {"inner_radius", number()},
                         {"outer_radius", number()},
                         {"absorb_radius", number()}});
    s["initial"] = table({{"type", string()},
                          {"particles", integer()},
                          {"placement", string()},
                          {"lattice", string()},
                          {"waves", {Kind::IntegerArray, nullptr}},
                          {"rows", {Kind::IntegerArray, nullptr}},
                          {"nu_exponent", number()},
                          {"jitter", number()},
                          {"seed", integer()},
                          {"x0", number()},
                          {"left", table(side)},
                          {"right", table(side)},
                          {"smoothing", number()},
                          {"thermal", string()},
                          {"density", string()},
                          {"mean", number()},
                          {"amplitude", number()},
                          {"inside", number()},
                          {"outside", number()},
                          {"x_lo", number()},
                          {"x_hi", number()},
                          {"P", number()},
                          {"v", number()},
                          {"N", number()},
                          {"lorentz", number()},
                          {"rho_ref", number()},
                          {"p_ref", number()},
                          {"v_max", number()},
                          {"K", number()},
                          {"alpha", number()},
                          {"L", number()},
                          {"strength", number()},
                          {"boost", {Kind::NumberArray, nullptr}},
                          {"centre", {Kind::NumberArray, nullptr}},
                          {"geometry", string()},
                          {"ux", number()},
                          {"sonic_radius", number()},
                          {"r_min", number()},
                          {"r_max", number()},
                          {"position", {Kind::NumberArray, nullptr}},
                          {"velocity", {Kind::NumberArray, nullptr}}});
    s["metric"] = table({{"type", string()},
                         {"amplitude", number()},
                         {"wavelength", number()},
                         {"lapse_amplitude", number()},
                         {"radial_amplitude", number()},
                         {"mass", number()},
                         {"spin", number()},
                         {"velocity", {Kind::NumberArray, nullptr}}});
    // [verify] is the harness's: its keys are checked by verification/src/verify_schema.cpp.
    s["verify"] = opaque();
    return s;
  }();
  return schema;
}

}  // namespace relsph::solver::scene_detail
