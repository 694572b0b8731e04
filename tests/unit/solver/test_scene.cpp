// Scene files (solver/scene.hpp): validation names the file, key and value; overrides.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "relsph/solver/errors.hpp"
#include "relsph/solver/scene.hpp"
#include "scene_errors.hpp"

namespace relsph::solver {
namespace {

const char* kScene = R"(
[scene]
name = "t"
[physics]
gamma = "4/3"
[time]
t_end = 0.1
[domain]
left = "frozen"
right = "frozen"
[initial]
type = "riemann"
particles = 100
left = { N = 10.0, P = 1.0 }
right = { N = 1.0, P = 0.1 }
[verify]
reference = "riemann"
full = [100, 200, 400, 800]
)";

std::string error_of(const std::string& text, const std::vector<std::string>& overrides = {}) {
  return testing::parse_error(text, overrides);
}

TEST(Scene, ParsesAndResolves) {
  const Scene s = parse_scene(kScene, "scene.toml");
  EXPECT_EQ(s.name, "t");
  EXPECT_NEAR(s.gamma, 4.0 / 3.0, 1e-15);
  EXPECT_EQ(s.initial.left.N, 10.0);
  EXPECT_EQ(s.domain.x().lower, BoundaryKind::Frozen);
  EXPECT_NE(s.text.find("particles = 100"), std::string::npos);
}

TEST(Scene, UnknownKeysAreErrorsNamingFileAndKey) {
  const std::string e = error_of(std::string(kScene) + "\n[physics2]\nx = 1\n");
  EXPECT_NE(e.find("scene.toml"), std::string::npos) << e;
  EXPECT_NE(e.find("physics2"), std::string::npos) << e;
  const std::string e2 =
      error_of(std::string(kScene).replace(std::string(kScene).find("gamma"), 5, "gama"));
  EXPECT_NE(e2.find("physics.gama"), std::string::npos) << e2;
}

TEST(Scene, NonFiniteNumbersAreErrors) {
  for (const char* v : {"inf", "-inf", "nan"}) {
    const std::string e = error_of(kScene, {std::string("time.t_end=") + v});
    EXPECT_NE(e.find("key 'time.t_end' = " + std::string(v)), std::string::npos) << e;
    EXPECT_NE(e.find("finite"), std::string::npos) << e;
  }
  const std::string e =
      error_of(kScene, {"dissipation.K_max=inf"});  // unbounded key, still refused
  EXPECT_NE(e.find("dissipation.K_max"), std::string::npos) << e;
}

// [verify] is the harness's section: the scene reader holds it as an opaque table, and
// verification's schema checks its keys (test_verify_spec.cpp).
TEST(Scene, TheVerifySectionIsLeftToTheHarness) {
  const Scene s = parse_scene(kScene, "scene.toml", {"verify.anything=[1, 2]"});
  EXPECT_EQ(s.table()["verify"]["anything"].as_array()->size(), 2u);
  EXPECT_EQ(s.reference, "riemann");
  const std::string text(kScene);
  const std::string e = error_of("verify = 3\n" + text.substr(0, text.find("[verify]")));
  EXPECT_NE(e.find("key 'verify' = 3 must be a table"), std::string::npos) << e;
}

TEST(Scene, FractionsAreParsedWhole) {
  for (const char* g :
       {"\"5/3x\"", "\"5//3\"", "\"/3\"", "\"1/\"", "\"inf/1\"", "\"\"", "\" 5/3\""}) {
    const std::string e = error_of(kScene, {std::string("physics.gamma=") + g});
    EXPECT_NE(e.find("physics.gamma"), std::string::npos) << g << ": " << e;
  }
  EXPECT_NE(error_of(kScene, {"physics.gamma=\"5/0\""}).find("divides by zero"), std::string::npos);
  EXPECT_NEAR(parse_scene(kScene, "scene.toml", {"physics.gamma=\"5/3\""}).gamma, 5.0 / 3.0, 1e-15);
}

TEST(Scene, KeysOfAnotherSetUpTypeAreErrors) {
  const std::string e = error_of(kScene, {"initial.lorentz=5"});
  EXPECT_NE(e.find("scene.toml"), std::string::npos) << e;
  EXPECT_NE(e.find("key 'initial.lorentz' = 5"), std::string::npos) << e;
  EXPECT_NE(e.find("initial.type = 'riemann'"), std::string::npos) << e;
  EXPECT_NE(e.find("'wall_inflow'"), std::string::npos) << e;
  EXPECT_NE(error_of(kScene, {"initial.position=[0.5]"}).find("'test_particle'"),
            std::string::npos);
  // Keys of several types name them all; the placement keys serve every SPH set-up.
  EXPECT_NE(error_of(kScene, {"initial.P=1"}).find("'sine', 'square', 'wall_inflow', 'noh'"),
            std::string::npos);
  EXPECT_EQ(
      error_of(kScene, {"initial.thermal=entropy", "initial.seed=3", "initial.nu_exponent=0.2"}),
      "");
}

// A test particle has no SPH sums, pressure, dissipation or Courant step: a key that would shape
// them is refused, not read and ignored.
TEST(Scene, TestParticlesRefuseTheKeysOfTheSphMethod) {
  const char* particle = R"(
[scene]
name = "tp"
[physics]
dimension = 1
[dissipation]
scheme = "none"
[time]
dt = 0.5
t_end = 1.0
[domain]
xmin = -20.0
xmax = 20.0
[metric]
type = "kerr_schild"
[initial]
type = "test_particle"
particles = 1
position = [10.0]
velocity = [0.0]
)";
  EXPECT_EQ(error_of(particle), "");
  for (const char* set :
       {"physics.gradient=\"integral\"", "physics.kernel=\"m4\"", "physics.eta=1.2",
        "physics.grad_h=false", "physics.gamma=1.5", "physics.eos=\"ideal\"", "time.cfl=0.2",
        "time.courant_speed=\"flow\"", "dissipation.scheme=\"switch\"", "dissipation.K=1"}) {
    const std::string key = std::string(set).substr(0, std::string(set).find('='));
    const std::string e = error_of(particle, {set});
    EXPECT_NE(e.find("key '" + key + "'"), std::string::npos) << set << ": " << e;
    EXPECT_NE(e.find("test particle"), std::string::npos) << set << ": " << e;
  }
}

TEST(Scene, MalformedTomlQuotesTheLine) {
  const std::string e = error_of(std::string(kScene) + "[dissipation]\nK_max == 2\n");
  EXPECT_NE(e.find("scene.toml:"), std::string::npos) << e;
  EXPECT_NE(e.find("(in: K_max == 2)"), std::string::npos) << e;
}

TEST(Scene, BadValuesNameTheKeyAndValue) {
  const std::string e = error_of(kScene, {"physics.kernel=quintic"});
  EXPECT_NE(e.find("physics.kernel"), std::string::npos) << e;
  EXPECT_NE(e.find("quintic"), std::string::npos) << e;
  const std::string gr = error_of(kScene, {"physics.gradient=\"matrix\""});
  EXPECT_NE(gr.find("physics.gradient"), std::string::npos) << gr;
  EXPECT_NE(gr.find("matrix"), std::string::npos) << gr;
  const std::string v = error_of(kScene, {"initial.left.v=1.5"});
  EXPECT_NE(v.find("initial.left.v"), std::string::npos) << v;
  EXPECT_NE(v.find("1.5"), std::string::npos) << v;
  EXPECT_NE(error_of(kScene, {"initial.right.N=-1"}).find("initial.right.N"), std::string::npos);
  EXPECT_NE(error_of(kScene, {"initial.right.P=-1"}).find("pressure"), std::string::npos);
  EXPECT_NE(error_of(kScene, {"physics.gamma=3"}).find("physics.gamma"), std::string::npos);
  EXPECT_NE(error_of(kScene, {"time.t_end=\"soon\""}).find("time.t_end"), std::string::npos);
  const std::string j = error_of(kScene, {"initial.jitter=0.7"});
  EXPECT_NE(j.find("initial.jitter"), std::string::npos) << j;
  EXPECT_NE(j.find("0.7"), std::string::npos) << j;
  EXPECT_NE(error_of(kScene, {"time.cfl=5"}).find("time.cfl"), std::string::npos);
  // The limiter's compression floor: >= 0, and only with a limiter to put a floor under.
  const std::string m =
      error_of(kScene, {"dissipation.scheme=\"switch\"", "dissipation.reconstruction=\"van_leer\"",
                        "dissipation.reconstruction_mach=-1"});
  EXPECT_NE(m.find("dissipation.reconstruction_mach"), std::string::npos) << m;
  EXPECT_NE(m.find("-1"), std::string::npos) << m;
  const std::string n =
      error_of(kScene, {"dissipation.scheme=\"switch\"", "dissipation.reconstruction_mach=1"});
  EXPECT_NE(n.find("needs dissipation.reconstruction"), std::string::npos) << n;
  EXPECT_EQ(
      error_of(kScene, {"dissipation.scheme=\"switch\"", "dissipation.reconstruction=\"van_leer\"",
                        "dissipation.reconstruction_mach=1"}),
      "");
  const std::string g =
      error_of(kScene, {"dissipation.scheme=\"switch\"", "dissipation.reconstruction=\"van_leer\"",
                        "dissipation.reconstruction_mach=1", "metric.type=\"gauge_wave\""});
  EXPECT_NE(g.find("flat space"), std::string::npos) << g;
  EXPECT_NE(g.find("dissipation.reconstruction_mach"), std::string::npos) << g;
}

TEST(Scene, LeapfrogIsAcceptedInFlatSpaceOnly) {
  EXPECT_EQ(error_of(kScene, {"time.integrator=\"leapfrog\""}), "");
  EXPECT_EQ(parse_scene(kScene, "scene.toml", {"time.integrator=\"leapfrog\""}).integrator,
            "leapfrog");
  const std::string g =
      error_of(kScene, {"time.integrator=\"leapfrog\"", "metric.type=\"gauge_wave\""});
  EXPECT_NE(g.find("time.integrator"), std::string::npos) << g;
  EXPECT_NE(g.find("flat space"), std::string::npos) << g;
  const std::string u = error_of(kScene, {"time.integrator=\"verlet\""});
  EXPECT_NE(u.find("leapfrog"), std::string::npos) << u;  // the known names are listed
}

// Block time steps: only with the leapfrog, levels in [0, 20], and their Courant number within
// (0, time.cfl]; each error names its key.
TEST(Scene, BlockStepsNeedTheLeapfrogAndValidLevels) {
  const std::string lf = "time.integrator=\"leapfrog\"";
  const Scene s =
      parse_scene(kScene, "scene.toml", {lf, "time.block_levels=3", "time.block_cfl=0.1"});
  EXPECT_EQ(s.block_levels, 3);
  EXPECT_EQ(s.block_cfl, 0.1);
  EXPECT_EQ(parse_scene(kScene, "scene.toml", {lf}).block_levels, -1);
  const std::string rk = error_of(kScene, {"time.block_levels=3"});
  EXPECT_NE(rk.find("time.block_levels"), std::string::npos) << rk;
  EXPECT_NE(rk.find("leapfrog"), std::string::npos) << rk;
  const std::string range = error_of(kScene, {lf, "time.block_levels=21"});
  EXPECT_NE(range.find("[0, 20]"), std::string::npos) << range;
  EXPECT_NE(error_of(kScene, {lf, "time.block_levels=-2"}).find("time.block_levels"),
            std::string::npos);
  // -1 turns them off, with any integrator (a sweep of a block-step scene against one step).
  EXPECT_EQ(parse_scene(kScene, "scene.toml", {"time.block_levels=-1"}).block_levels, -1);
  const std::string alone = error_of(kScene, {lf, "time.block_cfl=0.1"});
  EXPECT_NE(alone.find("time.block_cfl"), std::string::npos) << alone;
  const std::string above = error_of(kScene, {lf, "time.block_levels=2", "time.block_cfl=9"});
  EXPECT_NE(above.find("time.block_cfl"), std::string::npos) << above;
}

TEST(Scene, OverridesApplyAndUnknownOverridesFail) {
  const Scene s =
      parse_scene(kScene, "scene.toml", {"physics.kernel=wendland-c2", "initial.particles=64"});
  EXPECT_EQ(s.kernel, "wendland-c2");
  EXPECT_EQ(s.initial.particles, 64);
  EXPECT_NE(s.text.find("wendland-c2"), std::string::npos);
  EXPECT_NE(error_of(kScene, {"physics.colour=red"}).find("physics.colour"), std::string::npos);
  EXPECT_NE(error_of(kScene, {"noequals"}).find("section.key=value"), std::string::npos);
}

TEST(Scene, TomlSyntaxErrorsGiveTheLine) {
  const std::string e = error_of("[scene]\nname = \n");
  EXPECT_NE(e.find("scene.toml:2"), std::string::npos) << e;
}

// A scene based on another ([scene] base): the base's tables with the file's merged over them.
class SceneBase : public ::testing::Test {
 protected:
  void SetUp() override {
    // One directory per test: ctest runs the tests of this fixture in parallel.
    dir_ = std::filesystem::temp_directory_path() /
           ("relsph_test_scene_base_" + std::to_string(::getpid()) + "_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
    write("base.toml", kScene);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path write(const std::string& name, const std::string& text) const {
    std::ofstream(dir_ / name) << text;
    return dir_ / name;
  }
  std::string error_loading(const std::string& name) const {
    try {
      load_scene(dir_ / name);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }
  std::filesystem::path dir_;
};

TEST_F(SceneBase, TheFileOverridesItsBaseKeyByKey) {
  const auto child = write("child.toml", R"(
[scene]
base = "base.toml"
name = "child"
[time]
cfl = 0.6
[initial]
left = { N = 5.0, P = 2.0 }
[verify]
quick = [50, 100]
)");
  const Scene s = load_scene(child, {"time.t_end=0.2"});
  EXPECT_EQ(s.name, "child");
  EXPECT_DOUBLE_EQ(s.cfl, 0.6);
  EXPECT_DOUBLE_EQ(s.t_end, 0.2);            // an override still applies last
  EXPECT_DOUBLE_EQ(s.gamma, 4.0 / 3.0);      // from the base
  EXPECT_DOUBLE_EQ(s.initial.left.N, 5.0);   // an inline table merges key by key...
  EXPECT_DOUBLE_EQ(s.initial.right.N, 1.0);  // ...beside the base's other tables
  EXPECT_EQ(s.domain.x().lower, BoundaryKind::Frozen);
  EXPECT_EQ(s.table()["verify"]["quick"].as_array()->size(), 2u);  // arrays replace
  EXPECT_EQ(s.table()["scene"]["based_on"].value_or(std::string()), "base.toml");
  EXPECT_FALSE(s.table()["scene"]["base"].node());
  // The same scene written out in full parses to the same resolved text.
  EXPECT_EQ(parse_scene(s.text, "resolved.toml", {"time.t_end=0.2"}).text, s.text);
  // A base of a base.
  write("grandchild.toml", "[scene]\nbase = \"child.toml\"\nname = \"g\"\n[time]\ncfl = 0.9\n");
  const Scene g = load_scene(dir_ / "grandchild.toml");
  EXPECT_DOUBLE_EQ(g.cfl, 0.9);
  EXPECT_DOUBLE_EQ(g.initial.left.N, 5.0);
  EXPECT_EQ(g.table()["scene"]["based_on"].value_or(std::string()), "child.toml <- base.toml");
  // A base in another directory: the chain keeps the path as the file names it.
  std::filesystem::create_directories(dir_ / "sub");
  write("sub/mid.toml", "[scene]\nbase = \"../base.toml\"\nname = \"m\"\n");
  write("top.toml", "[scene]\nbase = \"sub/mid.toml\"\nname = \"top\"\n");
  EXPECT_EQ(load_scene(dir_ / "top.toml").table()["scene"]["based_on"].value_or(std::string()),
            "sub/mid.toml <- ../base.toml");
}

TEST_F(SceneBase, BadBasesAreErrorsNamingTheFileAndKey) {
  write("missing.toml", "[scene]\nbase = \"nowhere.toml\"\nname = \"m\"\n");
  EXPECT_NE(error_loading("missing.toml").find("scene.base' = 'nowhere.toml': no such file"),
            std::string::npos);
  write("unnamed.toml", "[scene]\nbase = \"base.toml\"\n");
  EXPECT_NE(error_loading("unnamed.toml").find("needs its own scene.name"), std::string::npos);
  write("a.toml", "[scene]\nbase = \"b.toml\"\nname = \"a\"\n");
  write("b.toml", "[scene]\nbase = \"a.toml\"\nname = \"b\"\n");
  EXPECT_NE(error_loading("a.toml").find("more than 8 bases deep"), std::string::npos);
  // An error in a base names the base.
  write("typo.toml", "[scene]\nname = \"t\"\n[physics]\nbogus = 1\n");
  write("on_typo.toml", "[scene]\nbase = \"typo.toml\"\nname = \"o\"\n");
  const std::string typo = error_loading("on_typo.toml");
  EXPECT_NE(typo.find("typo.toml: unknown key 'physics.bogus'"), std::string::npos) << typo;
  // A directory is no base; the base is not an override.
  std::filesystem::create_directories(dir_ / "folder.toml");
  write("on_folder.toml", "[scene]\nbase = \"folder.toml\"\nname = \"f\"\n");
  EXPECT_NE(error_loading("on_folder.toml").find("no such file"), std::string::npos);
  write("plain.toml", "[scene]\nbase = \"base.toml\"\nname = \"p\"\n");
  try {
    load_scene(dir_ / "plain.toml", {"scene.base=other.toml"});
    ADD_FAILURE() << "an override of scene.base was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot be overridden"), std::string::npos) << e.what();
  }
  write("number.toml", "[scene]\nbase = 3\nname = \"n\"\n");
  EXPECT_NE(error_loading("number.toml").find("key 'scene.base' = 3 must be a string"),
            std::string::npos);
  EXPECT_NE(error_of("[scene]\nbase = \"base.toml\"\nname = \"t\"\n").find("load the scene"),
            std::string::npos);
}

}  // namespace
}  // namespace relsph::solver

namespace relsph::solver {
namespace {

// 2-D/3-D keys: vector lengths, speeds as vectors, axes beyond the dimension, 1-D-only and
// multi-D-only keys, each named with its value.
TEST(Scene, MultiDimensionalKeysAreCheckedNamingTheKey) {
  const std::vector<std::string> two_d{"physics.dimension=2", "domain.bottom=periodic",
                                       "domain.top=periodic", "initial.placement=uniform"};
  const auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> all = two_d;
    all.insert(all.end(), extra.begin(), extra.end());
    return error_of(kScene, all);
  };
  EXPECT_EQ(with({}), "");
  const Scene s = parse_scene(kScene, "scene.toml", two_d);
  EXPECT_EQ(s.domain.axis[1].lower, BoundaryKind::Periodic);
  EXPECT_NE(with({"domain.zmin=0"}).find("domain.zmin"), std::string::npos);
  EXPECT_NE(with({"domain.top=open"}).find("periodic boundaries come in pairs"), std::string::npos);
  const std::string speed = with({"initial.left.v=0.6", "initial.left.vt=0.8"});
  EXPECT_NE(speed.find("initial.left.vt"), std::string::npos) << speed;
  EXPECT_NE(speed.find("0.8"), std::string::npos) << speed;
  EXPECT_NE(with({"initial.rows=[4, 4]"}).find("one entry per transverse axis"), std::string::npos);
  EXPECT_NE(with({"initial.lattice=close_packed"}).find("3-D"), std::string::npos);
  EXPECT_NE(with({"initial.placement=graded"}).find("initial.placement"), std::string::npos);
  EXPECT_NE(with({"initial.waves=[1, 1]"}).find("initial.waves"), std::string::npos);
  EXPECT_NE(error_of(kScene, {"initial.lattice=cubic"}).find("2-D/3-D"), std::string::npos);
  EXPECT_NE(error_of(kScene, {"initial.left.vt=0.5"}).find("initial.left.vt"), std::string::npos);
  EXPECT_NE(error_of(kScene, {"initial.type=vortex"}).find("2-D/3-D"), std::string::npos);
}

}  // namespace
}  // namespace relsph::solver
