// The `hallway` command line as its users run it: the built binary in a
// child process, its exit status, stdout and stderr. Each subcommand works
// on a small world, writes what it promises, refuses bad input with exit
// status 2 and one line on stderr that names what is wrong, and reports an
// output it cannot write with exit status 3 and one line naming the file.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <nlohmann/json.hpp>

namespace hallway {
namespace {

namespace fs = std::filesystem;

struct Result {
  int status = -1;  // exit status, -1 if the process did not exit normally
  std::string out;
  std::string err;
};

std::string Slurp(const fs::path& path) {
  std::ifstream f(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

// A scratch directory per test, removed afterwards.
class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / ("hallway_cli_" + std::to_string(getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Runs `hallway ARGS` (ARGS as a shell word list).
  Result Run(const std::string& args) const {
    const fs::path out = dir_ / "stdout.txt", err = dir_ / "stderr.txt";
    const std::string cmd = std::string("'") + HALLWAY_CLI + "' " + args + " > '" + out.string() + "' 2> '" + err.string() + "'";
    const int raw = std::system(cmd.c_str());
    Result r;
    r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    r.out = Slurp(out);
    r.err = Slurp(err);
    return r;
  }
  // Expects exit status `status` with one line on stderr that contains `names`.
  void ExpectOneLineError(int status, const std::string& args, const std::string& names) const {
    const Result r = Run(args);
    EXPECT_EQ(r.status, status) << args << "\n" << r.err;
    EXPECT_NE(r.err.find(names), std::string::npos) << args << ": stderr does not name " << names << ":\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << ": want one line on stderr:\n" << r.err;
  }
  // Bad input: exit status 2.
  void ExpectRefused(const std::string& args, const std::string& names) const { ExpectOneLineError(2, args, names); }
  // An output that cannot be written: exit status 3.
  void ExpectOutputFailed(const std::string& args, const std::string& names) const { ExpectOneLineError(3, args, names); }
  // A path under a regular file: no folder can be created there, even by root.
  std::string Unwritable(const std::string& name) const {
    std::ofstream(dir_ / "a_file") << "not a folder";
    return (dir_ / "a_file" / name).string();
  }
  std::string Path(const std::string& name) const { return (dir_ / name).string(); }
  // A T world in DIR/t (world.json, psm.json, world.glb).
  std::string GenT() const {
    const Result r = Run("gen --layout T --seed 3 --out " + Path("t"));
    EXPECT_EQ(r.status, 0) << r.err;
    return Path("t");
  }

  fs::path dir_;
};

TEST_F(Cli, HelpListsEverySubcommand) {
  const Result r = Run("--help");
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* sub : {"gen", "aos", "render", "truth", "demo", "bench"}) EXPECT_NE(r.out.find(sub), std::string::npos) << sub;
}

TEST_F(Cli, GenWritesTheWorldAndRegeneratesItBytewiseFromItsSpec) {
  const std::string t = GenT();
  for (const char* file : {"world.json", "psm.json", "world.glb"}) ASSERT_TRUE(fs::exists(fs::path(t) / file)) << file;
  EXPECT_EQ(nlohmann::json::parse(Slurp(fs::path(t) / "psm.json")).at("schema"), "hallway.psm/1");
  ASSERT_EQ(Run("gen --spec " + t + "/world.json --out " + Path("again")).status, 0);
  for (const char* file : {"world.json", "psm.json", "world.glb"})
    EXPECT_EQ(Slurp(fs::path(t) / file), Slurp(dir_ / "again" / file)) << file << " differs when regenerated from the spec";
}

TEST_F(Cli, GenRefusesBadInput) {
  ExpectRefused("gen --layout zigzag --seed 1 --out " + Path("x"), "--layout");
  ExpectRefused("gen --layout T --out " + Path("x"), "--seed");
  ExpectRefused("gen --layout T --seed 1 --ranges wide --out " + Path("x"), "--ranges");
  std::ofstream(Path("bad.json")) << R"({"schema": "hallway.world/1", "bogus": 1})";
  ExpectRefused("gen --spec " + Path("bad.json") + " --out " + Path("x"), "bogus");
  std::ofstream(Path("broken.json")) << "{";
  ExpectRefused("gen --spec " + Path("broken.json") + " --out " + Path("x"), "broken.json");
}

TEST_F(Cli, GenSamplesTheRareRanges) {
  // The same seed from the rare ranges is another world; its world.json
  // regenerates it exactly, and --ranges does not go with --spec.
  ASSERT_EQ(Run("gen --layout Y --seed 3 --ranges rare --format ply --out " + Path("rare")).status, 0);
  ASSERT_EQ(Run("gen --layout Y --seed 3 --format ply --out " + Path("default")).status, 0);
  EXPECT_NE(Slurp(Path("rare") + "/world.json"), Slurp(Path("default") + "/world.json"));
  ASSERT_EQ(Run("gen --spec " + Path("rare") + "/world.json --format ply --out " + Path("again")).status, 0);
  EXPECT_EQ(Slurp(Path("rare") + "/psm.json"), Slurp(Path("again") + "/psm.json"));
  ExpectRefused("gen --spec " + Path("rare") + "/world.json --ranges rare --out " + Path("x"), "--ranges");
}

TEST_F(Cli, AosPrintsTheStarAndRefusesBadInput) {
  const std::string t = GenT();
  const Result r = Run("aos " + t + "/psm.json --at 0,0,0 --png " + Path("aos.png"));
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json aos = nlohmann::json::parse(r.out);
  EXPECT_FALSE(aos.at("opportunities").empty());
  EXPECT_GT(fs::file_size(Path("aos.png")), 0u);
  ExpectRefused("aos " + Path("missing.json") + " --at 0,0,0", "missing.json");
  ExpectRefused("aos " + t + "/psm.json --at 0,zero,0", "--at");
  ExpectRefused("aos " + t + "/psm.json --at 0,0,0 --field-radius -1", "--field-radius");
  ExpectRefused("aos " + t + "/psm.json --at 0,0,0 --path-threshold 2", "--path-threshold");
  ExpectRefused("aos " + t + "/psm.json --at 0,0,0 --view-radius -1", "--view-radius");
}

TEST_F(Cli, RenderWritesAViewWithBothBackends) {
  const std::string t = GenT();
  for (const char* backend : {"embree", "osmesa"}) {
    const std::string out = Path(std::string("view_") + backend);
    const Result r = Run("render " + t + "/world.json --pose 0,0,0 --backend " + backend + " --width 96 --height 40 --out " + out);
    ASSERT_EQ(r.status, 0) << backend << ": " << r.err;
    for (const char* file : {"rgb.png", "depth.png", "depth.tiff", "labels.png", "depth_vis.png", "labels_vis.png", "camera.json"})
      EXPECT_TRUE(fs::exists(fs::path(out) / file)) << backend << ": " << file;
    const nlohmann::json camera = nlohmann::json::parse(Slurp(fs::path(out) / "camera.json"));
    EXPECT_EQ(camera.at("schema"), "hallway.camera/1");
    EXPECT_EQ(camera.at("width"), 96);
  }
}

TEST_F(Cli, RenderRefusesBadInput) {
  const std::string t = GenT();
  const std::string world = t + "/world.json --out " + Path("x");
  ExpectRefused("render " + world + " --pose 100,100,0", "outside");
  ExpectRefused("render " + world + " --pose nan,0,0", "--pose");
  ExpectRefused("render " + world + " --pose 0,0,0 --width 0", "--width");
  ExpectRefused("render " + world + " --pose 0,0,0 --backend vulkan", "--backend");
  ExpectRefused("render " + world + " --pose 0,0,0 --supersampling 9", "supersampling");
  ExpectRefused("render " + world, "--pose");
}

TEST_F(Cli, RenderedSequenceHasItsTruthPerFrame) {
  const std::string t = GenT();
  const std::string seq = Path("seq");
  const Result r = Run("render " + t + "/world.json --route auto --width 64 --height 27 --out " + seq);
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* file : {"manifest.json", "rgb.txt", "depth.txt", "groundtruth.txt"}) EXPECT_TRUE(fs::exists(fs::path(seq) / file)) << file;
  const Result frame = Run("truth " + seq + " --frame 10 --json");
  ASSERT_EQ(frame.status, 0) << frame.err;
  EXPECT_EQ(nlohmann::json::parse(frame.out).at("schema"), "hallway.truth/1");
  const Result summary = Run("truth " + seq + " --frame 0 --png " + Path("truth.png"));
  ASSERT_EQ(summary.status, 0) << summary.err;
  EXPECT_NE(summary.out.find("frame 0"), std::string::npos) << summary.out;
  EXPECT_GT(fs::file_size(Path("truth.png")), 0u);
  ExpectRefused("truth " + seq + " --frame 99999", "--frame");
  ExpectOutputFailed("truth " + seq + " --frame 0 --png " + Unwritable("truth.png"), Unwritable("truth.png"));
  fs::remove(fs::path(seq) / "truth" / "000005.json");
  ExpectRefused("truth " + seq + " --frame 5", "truth/000005.json");  // the real file name
  ExpectRefused("truth " + Path("no_sequence") + " --frame 0", "no_sequence");
  ExpectRefused("render " + t + "/world.json --route 0,99 --width 64 --height 27 --out " + Path("seq2"), "--route");
}

TEST_F(Cli, AnOutputThatCannotBeWrittenIsExitThreeWithOneLineNamingIt) {
  ExpectOutputFailed("demo --out /proc/forbidden", "/proc/forbidden");
  ExpectOutputFailed("gen --layout T --seed 3 --out " + Unwritable("t"), Unwritable("t"));
  const std::string t = GenT();
  ExpectOutputFailed("aos " + t + "/psm.json --at 0,0,0 --png " + Unwritable("aos.png"), Unwritable("aos.png"));
  ExpectOutputFailed("render " + t + "/world.json --pose 0,0,0 --width 32 --height 14 --out " + Unwritable("view"), Unwritable("view"));
  ExpectOutputFailed("render " + t + "/world.json --route auto --width 32 --height 14 --out " + Unwritable("seq"), Unwritable("seq"));
}

TEST_F(Cli, BenchRefusesAnUnknownBenchmark) { ExpectRefused("bench nosuch", "nosuch"); }

// Issue 15, "Found": each case reproduced as a new user found it.
TEST_F(Cli, ObjExportWithATextureInTheWayIsExitThreeNotACrash) {
  ASSERT_EQ(Run("gen --layout T --seed 3 --format obj --out " + Path("first")).status, 0);
  int textures = 0;
  for (const auto& e : fs::directory_iterator(Path("first")))
    if (e.path().extension() == ".png") fs::create_directories(Path("o") / e.path().filename()), ++textures;  // a folder where each texture goes
  ASSERT_GT(textures, 0);
  const Result r = Run("gen --layout T --seed 3 --format obj --out " + Path("o"));
  EXPECT_EQ(r.status, 3) << r.err;
  EXPECT_NE(r.err.find("cannot write"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(fs::exists(Path("o/world.obj")));
}

TEST_F(Cli, ValuesThatWouldBeGarbageAreRefused) {
  const std::string t = GenT();
  const std::string aos = "aos " + t + "/psm.json ";
  ExpectRefused(aos + "--at 0,0,0 --field-radius 9e307", "--field-radius");  // used to print a gateway [null, null]
  ExpectRefused(aos + "--at 0,0,0 --view-radius 1e308 --png " + Path("a.png"), "--view-radius");  // used to draw 1 x 1 pixels
  ExpectRefused(aos + "--at 0,0,0 --png ''", "--png");  // used to write nothing, silently
  for (const char* at : {"'1,2,3,'", "' 1,2,3'", "'1,2,3 '", "0x10,0,0", "1e309,0,0", "inf,0,0"}) ExpectRefused(aos + "--at " + at, "--at");
  ExpectRefused(aos + "--at \"$(printf '1\\n2,0,0')\"", "--at");  // a newline in a flag: still one line
  ExpectRefused("gen --layout \"$(printf 'T\\nL')\" --seed 1 --out " + Path("x"), "--layout");
  ExpectRefused(aos + "--at 0,0,0 --view-radius \"$(printf '1\\n2')\"", "--view-radius");
  ExpectRefused("gen --layout T --seed -1 --out " + Path("x"), "--seed");
  ExpectRefused("gen --layout T --seed 18446744073709551616 --out " + Path("x"), "--seed");
  EXPECT_EQ(Run("gen --layout T --seed 18446744073709551615 --out " + Path("max")).status, 0);
}

TEST_F(Cli, BadFilesAreExitTwoWithOneShortLine) {
  const std::string t = GenT();
  const std::string spec = Slurp(fs::path(t) / "world.json");
  const auto refused = [&](const std::string& name, const std::string& text, const std::string& names) {
    std::ofstream(Path(name)) << text;
    ExpectRefused("gen --spec " + Path(name) + " --out " + Path("x"), names);
  };
  ExpectRefused("gen --spec " + t + " --out " + Path("x"), "is a folder, not a file");  // was "internal error", exit 1
  ExpectRefused("aos " + t + " --at 0,0,0", "is a folder, not a file");
  // The spec with its ceiling height written as `value`.
  const auto with_ceiling = [&](const std::string& value) {
    const std::size_t at = spec.find("\"ceiling_height\": ") + 18;
    return std::string(spec).replace(at, spec.find_first_of(",\n", at) - at, value);
  };
  refused("overflow.json", with_ceiling("1e309"), "number overflow");
  refused("dup.json", std::string(spec).replace(spec.find("\"seed\""), 0, "\"seed\": 5, "), "seed: duplicate key");
  refused("trailing.json", spec + "x", "invalid JSON");
  refused("low.json", with_ceiling("5e-324"), "ceiling_height: must be >= 1");
  // A newline, a NUL or 10 MB inside a string: still one line, and short.
  refused("newline.json", "{\"schema\": \"a\\nb\"}", "schema");
  refused("huge.json", "{\"schema\": \"" + std::string(10'000'000, 'x') + "\"}", "schema");
  const Result r = Run("gen --spec " + Path("huge.json") + " --out " + Path("x"));
  EXPECT_LT(r.err.size(), 500u);
  std::ofstream(Path("psm_big_id.json")) << R"({"schema": "hallway.psm/1", "walls": [{"id": 4294967296, "alpha": 0, "d": 1, "segments": []}]})";
  ExpectRefused("aos " + Path("psm_big_id.json") + " --at 0,0,0", "walls[0].id: must be an integer in");
}

TEST_F(Cli, SequencesAreCompleteOrSayTheyAreNot) {
  const std::string t = GenT();
  const std::string seq = Path("seq"), render = "render " + t + "/world.json --route auto --width 32 --height 14 --out " + seq;
  ASSERT_EQ(Run(render + " --max-frames 12").status, 0);
  ExpectOutputFailed(render + " --max-frames 12", "the folder is not empty");
  const Result forced = Run(render + " --force --max-frames 6");
  ASSERT_EQ(forced.status, 0) << forced.err;
  EXPECT_EQ(Run("truth " + seq + " --frame 5").status, 0);
  ExpectRefused("truth " + seq + " --frame 6", "--frame");
  EXPECT_FALSE(fs::exists(fs::path(seq) / "rgb" / "000011.png")) << "--force leaves no frame of the older sequence";
  fs::remove(fs::path(seq) / "manifest.json");
  ExpectRefused("truth " + seq + " --frame 0", "incomplete sequence");
}

}  // namespace
}  // namespace hallway
