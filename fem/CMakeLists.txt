# fem: quadrature, shape functions, sparse matrices, UMFPACK, Newton, time formulas.
# Knows nothing of physics.
add_library(valvefsi_fem
  quadrature.cpp tetrahedron_quadrature.cpp
  csc_matrix.cpp
  umfpack_lu.cpp
  newton.cpp
  lcp_ipopt.cpp
  slaved_rows.cpp
  threads.cpp
  cell_partition.cpp
  differenced_columns.cpp
)
target_include_directories(valvefsi_fem PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(valvefsi_fem PUBLIC Eigen3::Eigen Threads::Threads PRIVATE UMFPACK::UMFPACK PkgConfig::IPOPT valvefsi_warnings)
