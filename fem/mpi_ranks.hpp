#pragma once
// The processes of a run started by mpirun (Open MPI or MPICH): MPI is started through PETSc
// when the launcher's environment says there are several, and a run is one process otherwise
// (a build without PETSc is always one). Every rank runs the same program on the same
// (replicated) mesh; a model that assembles only its own cells sums its residual and
// Jacobian over the ranks before the Dirichlet rows are set, and the linear solver
// (fem/petsc_solver) distributes the rows.

#include "fem/csc_matrix.hpp"

#include <Eigen/Core>

namespace valvefsi::fem {

struct Ranks {
  int rank = 0, size = 1;
};

// The processes mpirun launched (the launcher's environment: Open MPI, MPICH/Hydra, PMIx); 1
// without it.
int launched_processes();
// Starts MPI (PetscInitialize) if mpirun launched several processes; call once, first thing in
// main. Returns the ranks. Without mpirun or without PETSc: {0, 1}, and nothing started.
Ranks start_ranks(int* argc, char*** argv);
// The ranks of this run (start_ranks' result; {0, 1} before it).
Ranks ranks();
// Ends MPI if start_ranks started it.
void stop_ranks();

// The cells [begin, end) of `cells` this rank assembles: contiguous blocks, one per rank.
struct CellRange {
  int begin = 0, end = 0;
};
CellRange own_cells(int cells);

// Sums F (and J's values, when given) over the ranks, in place; nothing with one rank.
void sum_over_ranks(Eigen::VectorXd& F, CscMatrix* J);

}  // namespace valvefsi::fem
