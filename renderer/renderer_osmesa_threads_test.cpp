// llvmpipe reads its thread count (LP_NUM_THREADS) once per process, so
// OSMesa determinism across 1 and 2 threads is checked in two child
// processes of this test binary, each rendering the same view and writing
// its bytes and the number of llvmpipe worker threads it ran with.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "renderer/box_world_testing.h"
#include "renderer/renderer.h"
#include "worlds/generate.h"

namespace hallway {
namespace {

int CountLlvmpipeThreads() {
  int n = 0;
  for (const auto& task : std::filesystem::directory_iterator("/proc/self/task")) {
    std::ifstream comm(task.path() / "comm");
    std::string name;
    std::getline(comm, name);
    if (name.rfind("llvmpipe", 0) == 0) ++n;
  }
  return n;
}

// Runs only as a child of the test below (skipped otherwise).
TEST(RendererOsmesaThreadsChild, RenderAndWrite) {
  const char* out = std::getenv("HALLWAY_RENDER_CHILD_OUT");
  const char* threads = std::getenv("HALLWAY_RENDER_CHILD_THREADS");
  if (!out || !threads) GTEST_SKIP() << "runs only as a child of RendererOsmesaThreads";
  const World world = GenerateWorld(SampleSpec("T", 1));
  auto r = MakeRenderer(Backend::kOsmesa, world, {.threads = std::atoi(threads)});
  const PinholeIntrinsics K = PinholeIntrinsics::FromHorizontalFov(320, 133, 1.43);
  std::ofstream f(out, std::ios::binary);
  for (const Isometry3& T : SampleCameraPoses(world, 3, 29)) {
    const RenderedImage img = r->Render(K, T);
    for (const cv::Mat* m : {&img.rgb, &img.depth, &img.labels}) f.write(reinterpret_cast<const char*>(m->data), static_cast<std::streamsize>(m->total() * m->elemSize()));
  }
  f << "llvmpipe_threads=" << CountLlvmpipeThreads();
}

std::string Slurp(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

TEST(RendererOsmesaThreads, SameBytesForOneAndTwoLlvmpipeThreads) {
  char exe[4096];
  const ssize_t n = readlink("/proc/self/exe", exe, sizeof exe - 1);
  ASSERT_GT(n, 0);
  exe[n] = 0;
  const std::string dir = std::filesystem::temp_directory_path() / ("hallway_osmesa_threads_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  std::string bytes[2];
  for (int threads : {1, 2}) {
    const std::string out = dir + "/t" + std::to_string(threads) + ".bin";
    const std::string cmd = "env -u LP_NUM_THREADS HALLWAY_RENDER_CHILD_OUT=" + out + " HALLWAY_RENDER_CHILD_THREADS=" + std::to_string(threads) + " '" +
                            exe + "' --gtest_filter=RendererOsmesaThreadsChild.RenderAndWrite > /dev/null";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
    bytes[threads - 1] = Slurp(out);
  }
  std::filesystem::remove_all(dir);
  // Threads = 1 runs llvmpipe without workers (LP_NUM_THREADS=0), 2 with two.
  ASSERT_NE(bytes[0].find("llvmpipe_threads=0"), std::string::npos);
  ASSERT_NE(bytes[1].find("llvmpipe_threads=2"), std::string::npos);
  const std::size_t image_bytes = 3u * 320 * 133 * (3 + 4 + 2);
  ASSERT_GE(bytes[0].size(), image_bytes);
  ASSERT_GE(bytes[1].size(), image_bytes);
  EXPECT_TRUE(bytes[0].compare(0, image_bytes, bytes[1], 0, image_bytes) == 0) << "OSMesa output differs between 1 and 2 llvmpipe threads";
}

}  // namespace
}  // namespace hallway
