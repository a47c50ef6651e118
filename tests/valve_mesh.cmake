# valve_mesh: the 2D aortic-valve channel with a rigid hinged leaflet (mesh/valve_channel).
valvefsi_test(test_valve_mesh SOURCES test_valve_mesh.cpp LIBS valvefsi_mesh LABELS mesh)
valvefsi_test(test_conduit_with_bodies SOURCES test_conduit_with_bodies.cpp LIBS valvefsi_mesh LABELS mesh)
