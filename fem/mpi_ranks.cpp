#include "fem/mpi_ranks.hpp"

#include "fem/solve_failure.hpp"

#include <cstdlib>
#include <string>

#ifdef VALVEFSI_HAVE_PETSC
#include <petscsys.h>
#endif

namespace valvefsi::fem {
namespace {

Ranks g_ranks;
bool g_started = false;

}  // namespace

int launched_processes() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_SIZE"})
    if (const char* s = std::getenv(v)) return std::atoi(s);
  return 1;
}

Ranks start_ranks(int* argc, char*** argv) {
#ifdef VALVEFSI_HAVE_PETSC
  if (launched_processes() > 1 && !g_started) {
    if (PetscInitialize(argc, argv, nullptr, nullptr) != 0) throw SolveFailure("PETSc: PetscInitialize failed");
    g_started = true;
    MPI_Comm_rank(PETSC_COMM_WORLD, &g_ranks.rank);
    MPI_Comm_size(PETSC_COMM_WORLD, &g_ranks.size);
  }
#else
  (void)argc, (void)argv;
#endif
  return g_ranks;
}

Ranks ranks() { return g_ranks; }

void stop_ranks() {
#ifdef VALVEFSI_HAVE_PETSC
  if (g_started) PetscFinalize();
  g_started = false;
#endif
}

CellRange own_cells(int cells) {
  const long n = cells, r = g_ranks.rank, p = g_ranks.size;
  return {static_cast<int>(n * r / p), static_cast<int>(n * (r + 1) / p)};
}

void sum_over_ranks(Eigen::VectorXd& F, CscMatrix* J) {
#ifdef VALVEFSI_HAVE_PETSC
  if (g_ranks.size == 1) return;
  MPI_Allreduce(MPI_IN_PLACE, F.data(), static_cast<int>(F.size()), MPI_DOUBLE, MPI_SUM, PETSC_COMM_WORLD);
  if (J)
    MPI_Allreduce(MPI_IN_PLACE, J->values().data(), static_cast<int>(J->values().size()), MPI_DOUBLE, MPI_SUM,
                  PETSC_COMM_WORLD);
#else
  (void)F, (void)J;
#endif
}

}  // namespace valvefsi::fem
