// The exact Riemann solver against an independent implementation (tests/oracle/, pure Python,
// written without seeing exact/ and checked there against 40-digit arithmetic): 21 cases with
// tangential velocities, every wave pattern, star states, wave speeds and fan samples.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>

#include "relsph/exact/sr_riemann.hpp"

namespace relsph::exact {
namespace {

using nlohmann::json;

json load_oracle() {
  std::ifstream in(RELSPH_ORACLE_JSON);
  EXPECT_TRUE(in.good()) << "cannot read " << RELSPH_ORACLE_JSON;
  return json::parse(in);
}

PrimitiveState state(const json& j) {
  return {j.at("rho").get<double>(), j.at("p").get<double>(), j.at("vx").get<double>(),
          j.at("vt").get<double>()};
}

// Agreement to 1e-12 relative (absolute for velocities): both sides are good to ~1e-15.
void expect_close(double got, double want, double tol, const std::string& what) {
  EXPECT_LE(std::abs(got - want), tol * std::max(1.0, std::abs(want)))
      << what << ": " << got << " vs " << want;
}

TEST(Oracle, StarStatesWaveSpeedsAndSamplesAgree) {
  const json cases = load_oracle();
  ASSERT_GE(cases.size(), 20u);
  for (const json& c : cases) {
    const std::string name = c.at("name").get<std::string>();
    SCOPED_TRACE(name);
    const RiemannSolver rs(std::make_shared<IdealGas>(c.at("gamma").get<double>()),
                           state(c.at("left")), state(c.at("right")));
    EXPECT_EQ(rs.pattern(), c.at("pattern").get<std::string>());
    const double tol = 1e-12;
    expect_close(rs.star().p, c.at("p_star").get<double>(), tol, "p*");
    expect_close(rs.star().vx, c.at("vx_star").get<double>(), tol, "vx*");
    expect_close(rs.star().rho_left, c.at("rho_left_star").get<double>(), tol, "rho_L*");
    expect_close(rs.star().rho_right, c.at("rho_right_star").get<double>(), tol, "rho_R*");
    expect_close(rs.star().vt_left, c.at("vt_left_star").get<double>(), tol, "vt_L*");
    expect_close(rs.star().vt_right, c.at("vt_right_star").get<double>(), tol, "vt_R*");
    const json& waves = c.at("waves");
    const Wave* mine[2] = {&rs.left_wave(), &rs.right_wave()};
    const char* sides[2] = {"left", "right"};
    for (int k = 0; k < 2; ++k) {
      const json& w = waves.at(sides[k]);
      if (w.at("type").get<std::string>() == "shock") {
        ASSERT_EQ(mine[k]->kind, WaveKind::Shock);
        expect_close(mine[k]->speed, w.at("speed").get<double>(), tol,
                     std::string(sides[k]) + " shock");
      } else {
        ASSERT_EQ(mine[k]->kind, WaveKind::Rarefaction);
        expect_close(mine[k]->head, w.at("head_speed").get<double>(), tol,
                     std::string(sides[k]) + " head");
        expect_close(mine[k]->tail, w.at("tail_speed").get<double>(), tol,
                     std::string(sides[k]) + " tail");
      }
    }
    for (const json& s : c.at("samples")) {
      const double xi = s.at("xi").get<double>();
      const SampledState q = rs.sample(xi);
      const std::string where =
          "sample at xi = " + std::to_string(xi) + " (" + s.at("region").get<std::string>() + ")";
      expect_close(q.rho, s.at("rho").get<double>(), tol, where + " rho");
      expect_close(q.p, s.at("p").get<double>(), tol, where + " p");
      expect_close(q.vx, s.at("vx").get<double>(), tol, where + " vx");
      expect_close(q.vt, s.at("vt").get<double>(), tol, where + " vt");
    }
  }
}

}  // namespace
}  // namespace relsph::exact
