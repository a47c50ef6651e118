# Output: VTU/PVD fields, CSV history, JSON summary, progress line.
add_library(valvefsi_io
  atomic_file.cpp
  number_format.cpp
  xml_escape.cpp
  vtu_writer.cpp
  pvd_collection.cpp
  csv_history.cpp
  summary_json.cpp
  progress_line.cpp
  folder_lock.cpp
)
target_include_directories(valvefsi_io PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(valvefsi_io PUBLIC valvefsi_mesh Eigen3::Eigen PRIVATE valvefsi_warnings)
