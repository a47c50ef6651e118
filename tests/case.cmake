# Case files: reading, validation, overrides, round trip, broken files in tests/bad_cases/.
valvefsi_test(test_case SOURCES test_case.cpp LIBS valvefsi_app LABELS case)
