add_library(valvefsi_app
  ${CMAKE_CURRENT_SOURCE_DIR}/case_mesh.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/case_mesh_3d.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/boundary_data.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/flow_fields.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/flow_case.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/run_case.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/case_identity.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/output/csv_observers.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/output/field_observer.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/output/progress_observer.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/output/series_recorder.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/output/figures.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/shedding_statistics.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/flexible_case.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/valve_indices.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/bileaflet_case.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/valve_case.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/study/curve_difference.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/study/grid_convergence.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/study/study_config.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/study/study_plan.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/study/study_run.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/study/study_snakefile.cpp
)
# The version a checkpoint records: the project's, and the commit the build was configured at.
execute_process(COMMAND git -C ${PROJECT_SOURCE_DIR} rev-parse --short HEAD OUTPUT_VARIABLE VALVEFSI_COMMIT
                OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE VALVEFSI_COMMIT_FAILED)
if(VALVEFSI_COMMIT_FAILED OR NOT VALVEFSI_COMMIT)
  set(VALVEFSI_COMMIT "no git")
endif()
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/case_identity.cpp PROPERTIES
  COMPILE_DEFINITIONS "VALVEFSI_VERSION=\"${PROJECT_VERSION} (${VALVEFSI_COMMIT})\"")
# The figures (valvefsi report, studies, [output] figures) call scripts/report.py from the source tree.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/output/figures.cpp PROPERTIES
  COMPILE_DEFINITIONS VALVEFSI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(valvefsi_app PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(valvefsi_app PUBLIC valvefsi_case valvefsi_io valvefsi_solver PRIVATE valvefsi_warnings)

add_executable(valvefsi ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
target_link_libraries(valvefsi PRIVATE valvefsi_app CLI11::CLI11 valvefsi_warnings)

# The same program for mpirun (fem/mpi_ranks.hpp), without Ipopt (fem/lcp_none.cpp says why):
# its solve_lcp is its own, and neither Ipopt nor the sequential MUMPS it brings (with a
# stand-in MPI that shadows Open MPI's) is linked.
if(VALVEFSI_PETSC_FOUND)
  add_executable(valvefsi-mpi ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp ${PROJECT_SOURCE_DIR}/fem/lcp_none.cpp)
  target_link_libraries(valvefsi-mpi PRIVATE valvefsi_app CLI11::CLI11 valvefsi_warnings)
  set_target_properties(valvefsi-mpi PROPERTIES VALVEFSI_WITHOUT_IPOPT ON)
endif()

# A benchmark of the element assembly on 1 and N threads (prints figures; not a test).
add_executable(valvefsi_bench_assembly ${CMAKE_CURRENT_SOURCE_DIR}/bench/bench_assembly.cpp)
target_link_libraries(valvefsi_bench_assembly PRIVATE valvefsi_app valvefsi_warnings)

# A benchmark of remeshing a hinged leaflet: the generator against geometry files (prints figures).
add_executable(valvefsi_bench_remesh ${CMAKE_CURRENT_SOURCE_DIR}/bench/bench_remesh.cpp)
target_link_libraries(valvefsi_bench_remesh PRIVATE valvefsi_app valvefsi_warnings)

# The Schäfer–Turek 3D-1Z benchmark on P2/P1 tetrahedra (prints c_D, c_L, dp, cost; not a test).
add_executable(valvefsi_bench_cylinder_3d ${CMAKE_CURRENT_SOURCE_DIR}/bench/bench_cylinder_3d.cpp)
target_link_libraries(valvefsi_bench_cylinder_3d PRIVATE valvefsi_app valvefsi_warnings)
