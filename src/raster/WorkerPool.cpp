// src/raster/WorkerPool.cpp — see WorkerPool.h.
#include "raster/WorkerPool.h"

#include <system_error>

namespace gl_compat {

WorkerPool::~WorkerPool() {
  {
    std::lock_guard<std::mutex> lock(m_);
    stop_ = true;
  }
  wake_.notify_all();
  for (std::thread& t : threads_) t.join();
}

void WorkerPool::start() {
  started_ = true;
  // Only run() (on the owning context's thread) changes generation_, so reading it here
  // without the lock is safe; each worker waits for the next step from it.
  for (unsigned i = 1; i < wanted_; ++i) {
    try {
      threads_.emplace_back(&WorkerPool::workerLoop, this, i, generation_);
    } catch (const std::system_error&) {
      break;  // fewer threads: the same pixels, only slower
    }
  }
}

unsigned WorkerPool::participants() {
  if (!started_) start();
  return unsigned(threads_.size()) + 1;
}

void WorkerPool::workerLoop(unsigned index, uint64_t seen) {
  for (;;) {
    const std::function<void(unsigned)>* job;
    {
      std::unique_lock<std::mutex> lock(m_);
      wake_.wait(lock, [&] { return stop_ || generation_ != seen; });
      if (stop_) return;
      seen = generation_;
      job = job_;
    }
    (*job)(index);
    {
      std::lock_guard<std::mutex> lock(m_);
      if (--pending_ == 0) done_.notify_one();
    }
  }
}

unsigned WorkerPool::run(const std::function<void(unsigned)>& job) {
  const unsigned n = participants();
  if (n > 1) {
    {
      std::lock_guard<std::mutex> lock(m_);
      job_ = &job;
      pending_ = n - 1;
      ++generation_;
    }
    wake_.notify_all();
  }
  job(0);
  if (n > 1) {
    // The mutex hand-off orders every worker's writes before our return.
    std::unique_lock<std::mutex> lock(m_);
    done_.wait(lock, [&] { return pending_ == 0; });
    job_ = nullptr;
  }
  return n;
}

}  // namespace gl_compat
