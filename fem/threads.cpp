#include "fem/threads.hpp"

#include <atomic>
#include <cstdlib>
#include <thread>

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

}  // namespace valvefsi::fem
