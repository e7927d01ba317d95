// Writes the seed corpora of the fuzz targets from files our own code
// makes (nothing downloaded, nothing committed): DIR/<target>/NNN, one
// real input per file. Run by tests/fuzz/run_fuzz.sh before each target.
//   hallway_fuzz_seeds DIR
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include "engine/aos/extract_aos.h"
#include "engine/core/json_reader.h"
#include "engine/model/model_json.h"
#include "sim/sequence_format.h"
#include "tests/fuzz/fuzz_sequence.h"
#include "worlds/generate.h"
#include "worlds/spec_json.h"

namespace fs = std::filesystem;
using namespace hallway;

namespace {

void Put(const fs::path& dir, const std::string& target, int* counter, const std::string& bytes) {
  fs::create_directories(dir / target);
  char name[32];
  std::snprintf(name, sizeof name, "%03d", (*counter)++);
  std::ofstream(dir / target / name, std::ios::binary) << bytes;
}

std::string Slurp(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: hallway_fuzz_seeds DIR\n");
    return 2;
  }
  const fs::path dir = argv[1];
  int n = 0;
  for (std::string_view kind : kLayoutKinds) {
    const World world = GenerateWorld(SampleSpec(std::string(kind), 7));
    Put(dir, "world_spec", &n, DumpJson(ToJson(world.spec)));
    Put(dir, "psm", &n, DumpJson(ToJson(world.truth)));
    for (double x : {0.0, 1.0}) Put(dir, "aos", &n, DumpJson(ToJson(ExtractAos(world.truth, Pose2{x, 0.0, 0.3}))));
  }
  // A short sequence with a fake renderer: its camera, truth, poses and manifest.
  const fs::path seq = fs::temp_directory_path() / ("hallway_fuzz_seeds_" + std::to_string(::getpid()));
  fuzz::WriteSmallSequence(seq);
  Put(dir, "camera", &n, Slurp(seq / "camera.json"));
  Put(dir, "manifest", &n, Slurp(seq / "manifest.json"));
  for (int i = 0; i < 3; ++i) Put(dir, "truth", &n, Slurp(seq / "truth" / (FrameStem(i) + ".json")));
  for (const char* png : {"rgb/000000.png", "depth/000001.png", "labels/000002.png"}) Put(dir, "png", &n, Slurp(seq / png));
  Put(dir, "pose_text", &n, std::string(1, '\0') + Slurp(seq / "pose.txt"));
  Put(dir, "pose_text", &n, std::string(1, '\1') + Slurp(seq / "groundtruth.txt"));
  fs::remove_all(seq);
  for (const char* at : {"1.5,-2,90deg", "0,0,0", "3,4,-1.2"}) Put(dir, "cli_args", &n, std::string(1, '\0') + at);
  for (const char* angle : {"82deg", "-0.25"}) Put(dir, "cli_args", &n, std::string(1, '\1') + angle);
  Put(dir, "cli_args", &n, std::string(1, '\2') + "18446744073709551615");
  return 0;
}
