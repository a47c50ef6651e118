# Validation drivers (full-size runs against reference data; not part of ctest).
add_executable(tue_opening tue/tue_opening.cpp)
target_link_libraries(tue_opening PRIVATE valvefsi_app valvefsi_warnings)
