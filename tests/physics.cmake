valvefsi_test(test_navier_stokes SOURCES test_navier_stokes.cpp LIBS valvefsi_physics LABELS verification)
valvefsi_test(test_ale SOURCES test_ale.cpp LIBS valvefsi_physics LABELS verification)
