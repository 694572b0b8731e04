// The [verify] block (verification/verify_spec.hpp): the new gate kinds are read and checked,
// and bad values name the file and the key.
#include <gtest/gtest.h>

#include "relsph/solver/errors.hpp"
#include "relsph/verification/verify_spec.hpp"

namespace relsph::verification {
namespace {

const std::string kScene = R"(
[scene]
name = "t"
[physics]
gamma = "4/3"
[time]
t_end = 0.1
[domain]
left = "frozen"
right = "wall"
[initial]
type = "wall_inflow"
particles = 100
N = 1.0
P = 1e-10
lorentz = 10.0
[verify]
reference = "wall_shock"
full = [100, 200, 400, 800]
expect_failure = "rejected_steps"
)";

std::string error_of(const std::string& extra) {
  try {
    read_verify_spec(solver::parse_scene(kScene + extra, "scene.toml"));
  } catch (const solver::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(VerifySpec, ReadsFrontsCountersAndExpectedFailures) {
  const VerifySpec s = read_verify_spec(
      solver::parse_scene(kScene + "[[verify.front]]\nname = \"shock\"\nfield = \"N\"\nwindow = "
                                   "[0.7, 0.95]\nmax_offset = 0.001\n"
                                   "[verify.max_counters]\nrejected_steps = 0\ncold_floor = 3\n",
                          "scene.toml"));
  ASSERT_EQ(s.fronts.size(), 1u);
  EXPECT_EQ(s.fronts[0].name, "shock");
  EXPECT_EQ(s.fronts[0].window_min, 0.7);
  EXPECT_EQ(s.fronts[0].window_max, 0.95);
  EXPECT_EQ(s.fronts[0].max_offset, 0.001);
  EXPECT_EQ(s.max_counters.at("rejected_steps"), 0);
  EXPECT_EQ(s.max_counters.at("cold_floor"), 3);
  EXPECT_EQ(s.expect_failure, "rejected_steps");
}

TEST(VerifySpec, BadGatesNameTheFileAndKey) {
  const std::string reversed =
      error_of("[[verify.front]]\nfield = \"N\"\nwindow = [0.9, 0.8]\nmax_offset = 0.001\n");
  EXPECT_NE(reversed.find("scene.toml"), std::string::npos) << reversed;
  EXPECT_NE(reversed.find("verify.front"), std::string::npos) << reversed;
  const std::string field =
      error_of("[[verify.front]]\nfield = \"rho\"\nwindow = [0.7, 0.8]\nmax_offset = 0.001\n");
  EXPECT_NE(field.find("rho"), std::string::npos) << field;
  const std::string offset = error_of("[[verify.front]]\nfield = \"N\"\nwindow = [0.7, 0.8]\n");
  EXPECT_NE(offset.find("max_offset"), std::string::npos) << offset;
  const std::string negative = error_of("[verify.max_counters]\nrejected_steps = -1\n");
  EXPECT_NE(negative.find("verify.max_counters.rejected_steps"), std::string::npos) << negative;
  // The base scene expects "rejected_steps" to fail but bounds no such counter.
  const std::string undeclared = error_of("");
  EXPECT_NE(undeclared.find("verify.expect_failure"), std::string::npos) << undeclared;
  // Fields the schema knows but this reference does not measure would never be checked.
  for (const char* gate :
       {"[[verify.max_L1]]\nparticles = 400\nu = 0.1\n", "[verify.min_order]\neps = 1.0\n",
        "[verify.time_to_error]\nx = 0.01\n", "[verify.min_order]\nvt = 1.0\n"}) {
    const std::string e =
        error_of(std::string(gate) + "[verify.max_counters]\nrejected_steps = 0\n");
    EXPECT_NE(e.find("is not measured for reference = 'wall_shock' in 1-D"), std::string::npos)
        << e;
    EXPECT_NE(e.find("scene.toml"), std::string::npos) << e;
  }
  // The [verify] schema (verify_schema.cpp): unknown keys, wrong kinds and NaN, named.
  const auto error_with = [](const std::string& override_spec) -> std::string {
    try {
      read_verify_spec(solver::parse_scene(kScene, "scene.toml", {override_spec}));
    } catch (const solver::InputError& e) {
      return e.what();
    }
    return "";
  };
  const std::string nan = error_with("verify.region=[0.1, nan]");
  EXPECT_NE(nan.find("key 'verify.region'"), std::string::npos) << nan;
  EXPECT_NE(nan.find("must be finite"), std::string::npos) << nan;
  EXPECT_NE(error_with("verify.bogus=1").find("unknown key 'verify.bogus' = 1"), std::string::npos);
  EXPECT_NE(error_with("verify.quick=\"4\"").find("must be an array of integers"),
            std::string::npos);
  // At points (the Michel scene): no fronts, no plateau of a velocity, no vt.
  const std::string michel = std::string(RELSPH_SCENE_DIR) + "/michel_accretion_3d.toml";
  const auto michel_error = [&](const std::string& override_spec) -> std::string {
    try {
      read_verify_spec(solver::load_scene(michel, {override_spec}));
    } catch (const solver::InputError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(michel_error("verify.front=[{field = \"N\", window = [6.0, 8.0], max_offset = 0.1}]")
                .find("evaluated at points"),
            std::string::npos);
  EXPECT_NE(michel_error("verify.plateau=[{field = \"v\", region = [6.0, 8.0], max_relative = "
                         "0.1}]")
                .find("(or mdot)"),
            std::string::npos);
  EXPECT_NE(michel_error("verify.fields=[\"N\", \"vt\"]").find("unknown field 'vt'"),
            std::string::npos);
  EXPECT_EQ(michel_error("verify.expect_failure=\"accretion rate\""), "");
  // "ur" (the radial four-velocity) is measured about a hole, and nowhere else.
  EXPECT_EQ(michel_error("verify.min_order={ur = 0.8}"), "");
  EXPECT_EQ(michel_error("verify.fields=[\"n\", \"ur\"]"), "");
  const std::string ur =
      error_of("[verify.min_order]\nur = 0.8\n[verify.max_counters]\nrejected_steps = 0\n");
  EXPECT_NE(ur.find("is not measured for reference = 'wall_shock' in 1-D"), std::string::npos)
      << ur;
  const std::string unknown = error_of("[verify.max_counters]\nfloors = 1\n");
  EXPECT_NE(unknown.find("floors"), std::string::npos) << unknown;
  // The angular momentum is measured for the boosted vortex only.
  const std::string spin = error_of(
      "[verify.max_counters]\nrejected_steps = 1\n[verify.max_drift]\nangular_momentum = 1e-3\n");
  EXPECT_NE(spin.find("verify.max_drift.angular_momentum"), std::string::npos) << spin;
  EXPECT_NE(spin.find("wall_inflow"), std::string::npos) << spin;
}

}  // namespace
}  // namespace relsph::verification
