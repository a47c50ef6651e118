valvefsi_test(test_shedding_statistics SOURCES test_shedding_statistics.cpp LIBS valvefsi_app LABELS unit)
valvefsi_test(test_hinged_run SOURCES test_hinged_run.cpp LIBS valvefsi_app LABELS verification)
valvefsi_test(test_study SOURCES test_study.cpp LIBS valvefsi_app LABELS verification)
target_include_directories(test_study PRIVATE ${PROJECT_SOURCE_DIR})
add_dependencies(test_study valvefsi)
valvefsi_test(test_bodies_run SOURCES test_bodies_run.cpp LIBS valvefsi_app LABELS verification)
valvefsi_test(test_checkpoint SOURCES test_checkpoint.cpp LIBS valvefsi_app LABELS unit)
valvefsi_test(test_inflow_waveforms SOURCES test_inflow_waveforms.cpp LIBS valvefsi_app LABELS unit)
# The cell count estimated before meshing against Gmsh's, for the shipped cases' meshes.
valvefsi_test(test_cell_estimate SOURCES test_cell_estimate.cpp LIBS valvefsi_app LABELS mesh)
target_include_directories(test_cell_estimate PRIVATE ${PROJECT_SOURCE_DIR})
# Adaptive BDF2 steps: the error estimate, the controller, and the stepper on an ODE.
valvefsi_test(test_adaptive_steps SOURCES test_adaptive_steps.cpp LIBS valvefsi_solver LABELS verification)
valvefsi_test(test_kink_landing SOURCES test_kink_landing.cpp LIBS valvefsi_solver LABELS verification)
valvefsi_test(test_valve_indices SOURCES test_valve_indices.cpp LIBS valvefsi_app LABELS unit)
target_include_directories(test_valve_indices PRIVATE ${PROJECT_SOURCE_DIR})
# The VTU/PVD files of a valve run (through five remeshes) and a cylinder run, read back by VTK's
# own readers (Debian python3-vtk9): cell types, point counts against history.csv, field names,
# times; and a 3D file of quadratic tetrahedra, VTK's mid-node order (tests/vtk/check_output.py).
add_test(NAME VtkReaders.ReadEveryFileAValveAndACylinderRunWrite
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/vtk/check_output.py $<TARGET_FILE:valvefsi>
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/vtk_readers $<TARGET_FILE:valvefsi_bench_cylinder_3d>)
set_tests_properties(VtkReaders.ReadEveryFileAValveAndACylinderRunWrite PROPERTIES LABELS io FIXTURES_SETUP short_runs)
# The standard figures of those two runs: drawn by the valve run itself ([output] figures) and
# by `valvefsi report` for the cylinder (tests/report/check_figures.py).
add_test(NAME Report.FiguresOfAValveAndACylinderRun
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/report/check_figures.py $<TARGET_FILE:valvefsi>
                 ${CMAKE_CURRENT_BINARY_DIR}/vtk_readers)
set_tests_properties(Report.FiguresOfAValveAndACylinderRun PROPERTIES LABELS io FIXTURES_REQUIRED short_runs)
