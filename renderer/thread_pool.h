#pragma once
// A fixed set of worker threads that run the parts of one parallel loop at
// a time, made once and passed to whatever renders many frames (Ceres'
// context style: a shared costly resource passed in, never global), so no
// thread is created per Render call.
//
//   ThreadPool pool(4);                       // 3 workers + the calling thread
//   pool.ParallelFor(n, [&](int i) { ... });  // every i in [0, n) once; returns when all are done
//
// Which thread runs which index is not fixed: callers make each index's
// work independent of that (the renderer's bands of rows are). ParallelFor
// calls from several threads are served one after the other. The body must
// not throw (a broken invariant aborts: HALLWAY_CHECK).

#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace hallway {

class ThreadPool {
 public:
  // `threads` in all, the caller of ParallelFor included (0: every hardware
  // thread; 1: no worker, ParallelFor runs inline).
  explicit ThreadPool(int threads);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  // Threads that run a loop: the workers and the caller.
  int size() const { return static_cast<int>(workers_.size()) + 1; }

  // Runs body(i) for every i in [0, n) on at most `max_threads` of the
  // pool's threads (0: all of them) and returns when every call has ended.
  void ParallelFor(int n, const std::function<void(int)>& body, int max_threads = 0);

 private:
  void WorkerLoop(int worker);
  void RunParts();

  std::vector<std::thread> workers_;
  std::mutex loop_mutex_;  // one loop at a time
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  // The current loop, under mutex_.
  const std::function<void(int)>* body_ = nullptr;
  int n_ = 0;
  int next_ = 0;
  int running_ = 0;       // threads inside the loop
  int helpers_ = 0;       // workers that may still join the loop
  long generation_ = 0;   // bumped per loop
  bool stop_ = false;
};

}  // namespace hallway
