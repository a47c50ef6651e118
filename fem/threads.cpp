#include "fem/threads.hpp"

#include <atomic>
#include <cstdlib>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <thread>
#include <vector>

namespace valvefsi::fem {
namespace {
std::atomic<int> chosen{0};  // 0: the default
}

int default_thread_count() {
  if (const char* env = std::getenv("OMP_NUM_THREADS")) {
    char* end = nullptr;
    const long n = std::strtol(env, &end, 10);
    if (end != env && *end == '\0' && n > 0 && n <= 1024) return static_cast<int>(n);
  }
  const unsigned cores = std::thread::hardware_concurrency();
  return cores > 0 ? static_cast<int>(cores) : 1;
}

int thread_count() {
  const int n = chosen.load(std::memory_order_relaxed);
  return n > 0 ? n : default_thread_count();
}

void set_thread_count(int n) { chosen.store(n > 0 ? n : 0, std::memory_order_relaxed); }

namespace {

// Worker threads that sleep until a call hands them parts 1 .. parts-1 of its work.
class WorkerPool {
 public:
  ~WorkerPool() {
    {
      std::lock_guard lock(mutex_);
      stop_ = true;
    }
    wake_.notify_all();
    for (auto& t : threads_) t.join();
  }
  void run(int parts, const std::function<void(int)>& work) {
    std::unique_lock call(call_mutex_, std::try_to_lock);
    if (!call.owns_lock() || in_worker) {  // re-entered, or a second caller: no nesting
      for (int p = 0; p < parts; ++p) work(p);
      return;
    }
    {
      std::lock_guard lock(mutex_);
      while (static_cast<int>(threads_.size()) < parts - 1)
        threads_.emplace_back([this, id = static_cast<int>(threads_.size()) + 1] { serve(id); });
      work_ = &work, parts_ = parts, pending_ = parts - 1, ++generation_;
    }
    wake_.notify_all();
    work(0);
    std::unique_lock lock(mutex_);
    done_.wait(lock, [this] { return pending_ == 0; });
    work_ = nullptr;
  }

 private:
  void serve(int id) {
    in_worker = true;
    std::uint64_t seen = 0;
    std::unique_lock lock(mutex_);
    for (;;) {
      wake_.wait(lock, [&] { return stop_ || generation_ != seen; });
      if (stop_) return;
      seen = generation_;
      if (id >= parts_) continue;
      const auto* work = work_;
      lock.unlock();
      (*work)(id);
      lock.lock();
      if (--pending_ == 0) done_.notify_one();
    }
  }

  static thread_local bool in_worker;
  std::mutex call_mutex_, mutex_;
  std::condition_variable wake_, done_;
  std::vector<std::thread> threads_;
  const std::function<void(int)>* work_ = nullptr;
  int parts_ = 0, pending_ = 0;
  std::uint64_t generation_ = 0;
  bool stop_ = false;
};
thread_local bool WorkerPool::in_worker = false;

}  // namespace

void run_parts(int parts, const std::function<void(int)>& work) {
  if (parts <= 1) {
    if (parts == 1) work(0);
    return;
  }
  static WorkerPool pool;
  pool.run(parts, work);
}

}  // namespace valvefsi::fem
