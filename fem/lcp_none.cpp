// solve_lcp for valvefsi-mpi (apps/valvefsi.cmake), the program built without Ipopt: Debian's
// Ipopt is linked to the sequential MUMPS, whose stand-in MPI (libmpiseq) shadows Open MPI's
// MPI_Comm_rank in the same process, so that every rank of an mpirun believed itself rank 0.
// Its cases are the flows (no stops, no contact); a case with either stops here.
#include "fem/lcp_ipopt.hpp"

#include "fem/solve_failure.hpp"

namespace valvefsi::fem {

bool lcp_available() { return false; }

LcpResult solve_lcp(const Eigen::MatrixXd&, const Eigen::VectorXd&) {
  throw SolveFailure("stops and contact need Ipopt, which valvefsi-mpi is built without: run valve cases with "
                     "valvefsi (one process)");
}

}  // namespace valvefsi::fem
