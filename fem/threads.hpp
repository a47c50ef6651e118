#pragma once
// How many threads the element loops use, set once per process: `--threads N`, else the
// environment's OMP_NUM_THREADS (the variable users of parallel solvers already set), else
// every core. The loops are deterministic (fem/cell_colouring), so this changes the wall
// time and nothing else.

namespace valvefsi::fem {

int thread_count();
// n ≥ 1; 0 restores the default (OMP_NUM_THREADS, else the cores).
void set_thread_count(int n);
// The default alone: OMP_NUM_THREADS when it is a positive integer, else the cores.
int default_thread_count();

}  // namespace valvefsi::fem
