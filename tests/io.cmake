# Output writers: VTU/PVD, CSV history, JSON summary, progress line.
valvefsi_test(test_io SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_io.cpp LIBS valvefsi_io LABELS io)
