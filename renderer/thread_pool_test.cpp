// The thread pool: every index once per loop, loops reused many times and
// capped in threads, one loop at a time when called from several threads;
// and the Embree backend on a passed pool gives the same bytes as on its
// own pool of 1 and of 3 threads.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <mutex>
#include <numbers>
#include <set>
#include <thread>

#include "renderer/box_world_testing.h"
#include "renderer/embree_renderer.h"
#include "renderer/image_compare.h"
#include "renderer/thread_pool.h"
#include "worlds/world.h"

namespace hallway {
namespace {

TEST(ThreadPool, RunsEveryIndexOnceInEveryLoop) {
  ThreadPool pool(4);
  EXPECT_EQ(pool.size(), 4);
  for (int n : {0, 1, 3, 4, 5, 97, 1000}) {
    std::vector<std::atomic<int>> hits(static_cast<std::size_t>(n));
    pool.ParallelFor(n, [&](int i) { hits[static_cast<std::size_t>(i)].fetch_add(1); });
    for (int i = 0; i < n; ++i) ASSERT_EQ(hits[static_cast<std::size_t>(i)].load(), 1) << "n " << n << " i " << i;
  }
  std::atomic<long> sum{0};
  for (int loop = 0; loop < 500; ++loop) pool.ParallelFor(8, [&](int i) { sum += i; });
  EXPECT_EQ(sum.load(), 500L * 28);
}

TEST(ThreadPool, UsesAtMostTheThreadsAskedFor) {
  ThreadPool pool(4);
  for (int cap : {1, 2, 4}) {
    std::mutex m;
    std::set<std::thread::id> ids;
    std::atomic<int> inside{0}, most{0};
    pool.ParallelFor(64, [&](int) {
      const int now = ++inside;
      for (int seen = most.load(); now > seen && !most.compare_exchange_weak(seen, now);) {
      }
      std::this_thread::sleep_for(std::chrono::microseconds(200));
      {
        std::lock_guard<std::mutex> lock(m);
        ids.insert(std::this_thread::get_id());
      }
      --inside;
    }, cap);
    EXPECT_LE(most.load(), cap) << cap;
    EXPECT_LE(static_cast<int>(ids.size()), cap) << cap;
  }
  // One thread: inline, on the caller.
  ThreadPool one(1);
  EXPECT_EQ(one.size(), 1);
  std::thread::id ran;
  one.ParallelFor(1, [&](int) { ran = std::this_thread::get_id(); });
  EXPECT_EQ(ran, std::this_thread::get_id());
}

TEST(ThreadPool, LoopsFromSeveralThreadsRunOneAfterTheOther) {
  ThreadPool pool(3);
  std::atomic<int> total{0};
  std::vector<std::thread> callers;
  for (int c = 0; c < 4; ++c)
    callers.emplace_back([&] {
      for (int loop = 0; loop < 50; ++loop) pool.ParallelFor(10, [&](int) { ++total; });
    });
  for (std::thread& t : callers) t.join();
  EXPECT_EQ(total.load(), 4 * 50 * 10);
}

TEST(ThreadPool, EmbreeOnAPassedPoolGivesTheSameBytes) {
  const World world = render_testing::BoxCorridor(10.0, 2.0, 2.5);
  const PinholeIntrinsics K = PinholeIntrinsics::FromHorizontalFov(160, 66, 82.0 * std::numbers::pi / 180.0);
  const Isometry3 T = CameraPoseOnRobot({2.0, 0.3, 0.4}, CameraMount{.height = 1.2, .tilt = 0.1});
  EmbreeRenderer alone(world, {.threads = 1, .supersampling = 2});
  const RenderedImage want = alone.Render(K, T);
  ThreadPool pool(3);
  EmbreeRenderer shared_a(world, {.threads = 0, .supersampling = 2}, EmbreeQuery::kPacket16, &pool);
  EmbreeRenderer shared_b(world, {.threads = 2, .supersampling = 2}, EmbreeQuery::kPacket16, &pool);
  EmbreeRenderer own(world, {.threads = 3, .supersampling = 2});
  for (Renderer* r : std::initializer_list<Renderer*>{&shared_a, &shared_b, &own, &shared_a})
    for (int k = 0; k < 3; ++k) {
      EXPECT_TRUE(IdenticalRenders(r->Render(K, T), want)) << k;
    }
}

}  // namespace
}  // namespace hallway
