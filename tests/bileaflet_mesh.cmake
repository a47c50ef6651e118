# bileaflet_mesh: the 2D bileaflet mechanical valve in a straight or expanding conduit
# (mesh/bileaflet_channel).
valvefsi_test(test_bileaflet_channel SOURCES test_bileaflet_channel.cpp LIBS valvefsi_mesh LABELS mesh)
