# URDF rigid joints: the TU/e leaflet file and one broken file per error in tests/urdf/.
valvefsi_test(test_urdf_hinge SOURCES test_urdf_hinge.cpp LIBS valvefsi_physics LABELS physics)
