# mesh motion: harmonic / pseudo-elastic extension of boundary displacements.
valvefsi_test(test_mesh_motion SOURCES test_mesh_motion.cpp LIBS valvefsi_mesh LABELS mesh)
