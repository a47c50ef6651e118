# The valvefsi program end to end (runs ${PROJECT_BINARY_DIR}/apps/valvefsi).
# test_valvefsi_cli.cpp is built twice: the bad-input and Newton-failure tests ("input"),
# and with VALVEFSI_CLI_RESTART_TESTS the restart tests ("restart").
valvefsi_test(test_valvefsi_cli SOURCES test_valvefsi_cli.cpp LABELS input)
target_include_directories(test_valvefsi_cli PRIVATE ${PROJECT_SOURCE_DIR})
add_dependencies(test_valvefsi_cli valvefsi)

valvefsi_test(test_valvefsi_restart SOURCES test_valvefsi_cli.cpp LABELS restart)
target_compile_definitions(test_valvefsi_restart PRIVATE VALVEFSI_CLI_RESTART_TESTS)
target_include_directories(test_valvefsi_restart PRIVATE ${PROJECT_SOURCE_DIR})
add_dependencies(test_valvefsi_restart valvefsi)

# Reduced Schäfer-Turek validation: the shipped cases on coarse meshes, < ~60 s each.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/test_validation_small.cpp)
  valvefsi_test(test_validation_small SOURCES test_validation_small.cpp LABELS validation)
  target_include_directories(test_validation_small PRIVATE ${PROJECT_SOURCE_DIR})
  add_dependencies(test_validation_small valvefsi)
endif()

# The thesis's body integrator family on the chapter VII valve (Table VII.3 patterns).
valvefsi_test(test_integrator_family_valve SOURCES test_integrator_family_valve.cpp LABELS verification)
target_include_directories(test_integrator_family_valve PRIVATE ${PROJECT_SOURCE_DIR})
add_dependencies(test_integrator_family_valve valvefsi)
valvefsi_test(test_partitioned_valve SOURCES test_partitioned_valve.cpp LABELS verification)
target_include_directories(test_partitioned_valve PRIVATE ${PROJECT_SOURCE_DIR})
add_dependencies(test_partitioned_valve valvefsi)
valvefsi_test(test_gap_block SOURCES test_gap_block.cpp LIBS Eigen3::Eigen LABELS verification)
target_include_directories(test_gap_block PRIVATE ${PROJECT_SOURCE_DIR})
add_dependencies(test_gap_block valvefsi)
valvefsi_test(test_flexible_case SOURCES test_flexible_case.cpp LABELS verification)
target_include_directories(test_flexible_case PRIVATE ${PROJECT_SOURCE_DIR})
add_dependencies(test_flexible_case valvefsi)
valvefsi_test(test_bileaflet_case SOURCES test_bileaflet_case.cpp LABELS verification)
target_include_directories(test_bileaflet_case PRIVATE ${PROJECT_SOURCE_DIR})
add_dependencies(test_bileaflet_case valvefsi)
valvefsi_test(test_remesh_lattice SOURCES test_remesh_lattice.cpp LIBS Eigen3::Eigen LABELS verification)
target_include_directories(test_remesh_lattice PRIVATE ${PROJECT_SOURCE_DIR})
add_dependencies(test_remesh_lattice valvefsi)
valvefsi_test(test_periodic_state SOURCES test_periodic_state.cpp LIBS valvefsi_solver LABELS verification)
target_include_directories(test_periodic_state PRIVATE ${PROJECT_SOURCE_DIR})
add_dependencies(test_periodic_state valvefsi)
valvefsi_test(test_stop_event_locator SOURCES test_stop_event_locator.cpp LABELS verification)
target_include_directories(test_stop_event_locator PRIVATE ${PROJECT_SOURCE_DIR})
add_dependencies(test_stop_event_locator valvefsi)

# The checkpoint fuzz harness's copy of the loaders against the checkpoints the program writes.
valvefsi_test(test_checkpoint_sections SOURCES test_checkpoint_sections.cpp LIBS valvefsi_app LABELS restart)
target_include_directories(test_checkpoint_sections PRIVATE ${PROJECT_SOURCE_DIR})
add_dependencies(test_checkpoint_sections valvefsi)
# 3D cases through the program: 3D-1Z on a coarse mesh, a restart on tetrahedra, bad 3D input.
valvefsi_test(test_flow_3d_cli SOURCES test_flow_3d_cli.cpp LABELS input)
target_include_directories(test_flow_3d_cli PRIVATE ${PROJECT_SOURCE_DIR})
add_dependencies(test_flow_3d_cli valvefsi)
# mpirun -n 2 valvefsi-mpi against one process, on a 3D and a 2D case, and a 2-rank restart
# against the uninterrupted 2-rank run (tests/mpi/check_two_ranks.py).
find_program(MPIRUN mpirun)
if(TARGET valvefsi-mpi AND MPIRUN)
  add_test(NAME MpiRun.TwoRanksGiveTheOneProcessResult
           COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/mpi/check_two_ranks.py $<TARGET_FILE:valvefsi-mpi>
                   ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/mpi_two_ranks $<TARGET_FILE:valvefsi>)
  set_tests_properties(MpiRun.TwoRanksGiveTheOneProcessResult PROPERTIES LABELS mpi PROCESSORS 2)
endif()
