valvefsi_test(test_fem SOURCES test_fem.cpp LIBS valvefsi_fem LABELS unit)
