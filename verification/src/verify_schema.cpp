// The keys of a scene's [verify] block (the harness's section: the solver's scene schema holds
// it as an opaque table, toml_schema.hpp).
#include "relsph/solver/toml_schema.hpp"
#include "relsph/verification/verify_spec.hpp"

namespace relsph::verification {

using solver::schema::boolean;
using solver::schema::integer;
using solver::schema::Kind;
using solver::schema::number;
using solver::schema::Schema;
using solver::schema::string;
using solver::schema::table;
using solver::schema::table_array;

namespace {
solver::schema::Key make_verify_schema() {
  // Field names any reference measures; read_verify_spec refuses those its own does not.
  const Schema fields{{"N", number()}, {"n", number()}, {"v", number()},   {"vt", number()},
                      {"P", number()}, {"u", number()}, {"eps", number()}, {"x", number()},
                      {"r", number()}, {"ur", number()}};
  Schema bound = fields;
  bound["particles"] = integer();
  const Schema drift{{"baryons", number()},
                     {"momentum", number()},
                     {"energy", number()},
                     {"angular_momentum", number()}};
  return table({{"reference", string()},
                {"fields", {Kind::StringArray, nullptr}},
                {"average", string()},
                {"region", {Kind::NumberArray, nullptr}},
                {"quick", {Kind::IntegerArray, nullptr}},
                {"full", {Kind::IntegerArray, nullptr}},
                {"max_L1", table_array(bound)},
                {"min_order", table(fields)},
                {"time_to_error", table(fields)},
                {"max_drift", table(drift)},
                {"regression_tolerance", number()},
                {"expect_failure", string()},
                {"bit_stable", boolean()},
                {"front", table_array({{"name", string()},
                                       {"field", string()},
                                       {"window", {Kind::NumberArray, nullptr}},
                                       {"max_offset", number()},
                                       {"at_particles", integer()}})},
                {"max_counters", table({{"cold_floor", integer()},
                                        {"rejected_steps", integer()},
                                        {"admissibility_limited_steps", integer()},
                                        {"density_iterations", integer()},
                                        {"recovery_iterations", integer()},
                                        {"resorts", integer()}})},
                {"plateau", table_array({{"field", string()},
                                         {"region", {Kind::NumberArray, nullptr}},
                                         {"max_relative", number()},
                                         {"at_particles", integer()}})},
                {"notes", string()},
                {"zoom", {Kind::NumberArray, nullptr}}});
}
}  // namespace

const solver::schema::Schema& verify_schema() {
  static const Schema schema = *make_verify_schema().sub;
  return schema;
}

}  // namespace relsph::verification
