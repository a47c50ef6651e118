valvefsi_test(test_fem SOURCES test_fem.cpp LIBS valvefsi_fem LABELS unit)
valvefsi_test(test_dependencies SOURCES test_dependencies.cpp LIBS PkgConfig::IPOPT urdfdom_iface LABELS unit)
valvefsi_test(test_partitioned_coupling SOURCES test_partitioned_coupling.cpp LIBS valvefsi_physics LABELS unit)
# 3D: P2/P1 Taylor–Hood on tetrahedra (issue 22): quadrature, shape functions, the box mesh,
# the Jacobian, spatial orders on four meshes.
valvefsi_test(test_navier_stokes_3d SOURCES test_navier_stokes_3d.cpp LIBS valvefsi_physics LABELS verification)
valvefsi_test(test_boundary_pressure_3d SOURCES test_boundary_pressure_3d.cpp LIBS valvefsi_physics LABELS verification)
