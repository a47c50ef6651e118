valvefsi_test(test_fem SOURCES test_fem.cpp LIBS valvefsi_fem LABELS unit)
valvefsi_test(test_dependencies SOURCES test_dependencies.cpp LIBS PkgConfig::IPOPT urdfdom_iface LABELS unit)
valvefsi_test(test_partitioned_coupling SOURCES test_partitioned_coupling.cpp LIBS valvefsi_physics LABELS unit)
