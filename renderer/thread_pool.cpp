#include "renderer/thread_pool.h"

#include <algorithm>

#include "engine/core/error.h"

namespace hallway {

ThreadPool::ThreadPool(int threads) {
  HALLWAY_CHECK(threads >= 0) << "threads " << threads;
  const int n = threads > 0 ? threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  workers_.reserve(static_cast<std::size_t>(n - 1));
  for (int i = 0; i + 1 < n; ++i) workers_.emplace_back([this, i] { WorkerLoop(i); });
}

ThreadPool::~ThreadPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  for (std::thread& t : workers_) t.join();
}

// Takes indices until none is left (mutex_ held on entry and on return).
void ThreadPool::RunParts() {
  ++running_;
  while (next_ < n_) {
    const int i = next_++;
    mutex_.unlock();
    (*body_)(i);
    mutex_.lock();
  }
  if (--running_ == 0) done_.notify_all();
}

void ThreadPool::WorkerLoop(int /*worker*/) {
  std::unique_lock<std::mutex> lock(mutex_);
  long seen = generation_;
  for (;;) {
    wake_.wait(lock, [&] { return stop_ || generation_ != seen; });
    if (stop_) return;
    seen = generation_;
    if (helpers_ == 0) continue;  // the loop wants fewer threads
    --helpers_;
    RunParts();
  }
}

void ThreadPool::ParallelFor(int n, const std::function<void(int)>& body, int max_threads) {
  if (n <= 0) return;
  const int threads = std::min({max_threads > 0 ? max_threads : size(), size(), n});
  if (threads == 1) {
    for (int i = 0; i < n; ++i) body(i);
    return;
  }
  std::lock_guard<std::mutex> one_loop(loop_mutex_);
  std::unique_lock<std::mutex> lock(mutex_);
  body_ = &body;
  n_ = n;
  next_ = 0;
  helpers_ = threads - 1;
  ++generation_;
  wake_.notify_all();
  RunParts();
  // Every index is handed out; wait for the calls still running.
  done_.wait(lock, [&] { return running_ == 0; });
  helpers_ = 0;  // a worker woken late finds nothing to do
  body_ = nullptr;
}

}  // namespace hallway
