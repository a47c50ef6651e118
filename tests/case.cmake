# Case files: reading, validation, overrides, round trip, broken files in tests/bad_cases/.
valvefsi_test(test_case SOURCES test_case.cpp LIBS valvefsi_app LABELS case)
# cases/KEYS.md is generated from the key declarations: fails while the file in the tree is stale.
valvefsi_test(test_keys_doc SOURCES test_keys_doc.cpp LIBS valvefsi_case LABELS case)
# Every shipped case valid against cases/valvefsi-case.schema.json, every bad case refused by it
# unless tests/schema/program_only.txt says why only the program can (Debian python3-jsonschema).
add_test(NAME CaseSchema.ShippedCasesValidBadCasesRefused
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/schema/check_cases.py ${PROJECT_SOURCE_DIR})
set_tests_properties(CaseSchema.ShippedCasesValidBadCasesRefused PROPERTIES LABELS case)
# A 4-run study by the built-in driver and by the Snakemake workflow `valvefsi study --snakefile`
# writes, run with snakemake -j 2: the same study.csv and curve_orders.csv (Debian snakemake).
add_test(NAME StudySnakemake.TheWorkflowGivesTheBuiltInDriversTable
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/study/check_snakemake.py $<TARGET_FILE:valvefsi>
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/study_snakemake)
set_tests_properties(StudySnakemake.TheWorkflowGivesTheBuiltInDriversTable PROPERTIES LABELS verification)
