# mesh: generated and read meshes, checked by integrating over them.
valvefsi_test(test_mesh SOURCES test_mesh.cpp LIBS valvefsi_mesh LABELS mesh)
