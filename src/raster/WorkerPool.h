// src/raster/WorkerPool.h — a fixed set of threads that run one job at a time for the
// rasterizer (DESIGN.md Performance: "tile binning with a worker pool"). One pool per context
// (TileBinner owns it), so contexts current on different threads never wait for each other.
// Threads start on the first run(), sleep on a condition variable between jobs (no spinning)
// and are joined by the destructor.
#pragma once
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace gl_compat {

class WorkerPool {
 public:
  // participants: the calling thread plus participants - 1 workers.
  explicit WorkerPool(unsigned participants) : wanted_(participants ? participants : 1) {}
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  // Calls job(i) once for every participant i (i = 0 on the calling thread, the others on the
  // workers) and returns when all calls have returned. Returns the number of participants,
  // which is smaller than asked if threads could not be created.
  unsigned run(const std::function<void(unsigned)>& job);

  // The number of participants run() will use (starts the threads if they are not running).
  unsigned participants();

 private:
  void start();
  void workerLoop(unsigned index, uint64_t seen);

  unsigned wanted_;
  bool started_ = false;
  std::vector<std::thread> threads_;
  std::mutex m_;
  std::condition_variable wake_, done_;
  const std::function<void(unsigned)>* job_ = nullptr;  // guarded by m_
  uint64_t generation_ = 0;                             // guarded by m_: one step per job
  unsigned pending_ = 0;                                // guarded by m_: workers still running
  bool stop_ = false;                                   // guarded by m_
};

}  // namespace gl_compat
