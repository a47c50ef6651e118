# Case files: reading, validation, overrides, round trip, broken files in tests/bad_cases/.
valvefsi_test(test_case SOURCES test_case.cpp LIBS valvefsi_app LABELS case)
# cases/KEYS.md is generated from the key declarations: fails while the file in the tree is stale.
valvefsi_test(test_keys_doc SOURCES test_keys_doc.cpp LIBS valvefsi_case LABELS case)
