# mesh: generated and read meshes, checked by integrating over them.
valvefsi_test(test_mesh SOURCES test_mesh.cpp LIBS valvefsi_mesh LABELS mesh)
valvefsi_test(test_mesh_snapshot SOURCES test_mesh_snapshot.cpp LIBS valvefsi_mesh LABELS mesh)
target_include_directories(test_mesh_snapshot PRIVATE ${PROJECT_SOURCE_DIR})
valvefsi_test(test_galerkin_transfer SOURCES test_galerkin_transfer.cpp LIBS valvefsi_mesh LABELS mesh)
