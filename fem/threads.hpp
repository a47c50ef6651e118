#pragma once
// How many threads the element loops use, set once per process: `--threads N`, else the
// environment's OMP_NUM_THREADS (the variable users of parallel solvers already set), else
// every core. The loops are deterministic (fem/cell_colouring), so this changes the wall
// time and nothing else.

#include <algorithm>
#include <exception>
#include <functional>
#include <vector>

namespace valvefsi::fem {

int thread_count();
// n ≥ 1; 0 restores the default (OMP_NUM_THREADS, else the cores).
void set_thread_count(int n);
// The default alone: OMP_NUM_THREADS when it is a positive integer, else the cores.
int default_thread_count();

// Runs work(p) for p in [0, parts) at once: p = 0 on the caller's thread, the others on
// worker threads kept for the process (started when first needed, asleep on a condition
// variable between calls, rather than started and joined at every assembly, ~30 µs each).
// work must not throw; a call from inside another's work runs its parts one after the other.
void run_parts(int parts, const std::function<void(int)>& work);

// Runs f(part, begin, end) on `parts` consecutive ranges of [0, n) at once, part p on thread p
// (the caller's thread is part 0). Independent work only: what each part writes is its own
// (per-part outputs that the caller joins in part order keep the one-thread result). An
// exception from the lowest part that threw is rethrown after all have ended.
template <class F>
void for_each_range(int n, int parts, F&& f) {
  parts = std::max(1, std::min(parts, n));
  std::vector<std::exception_ptr> error(parts);
  run_parts(parts, [&](int p) {
    try {
      f(p, static_cast<int>(static_cast<long>(n) * p / parts), static_cast<int>(static_cast<long>(n) * (p + 1) / parts));
    } catch (...) {
      error[p] = std::current_exception();
    }
  });
  for (const auto& e : error)
    if (e) std::rethrow_exception(e);
}

}  // namespace valvefsi::fem
