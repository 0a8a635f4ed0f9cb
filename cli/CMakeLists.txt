# orrery_cli: the command-line conventions orreryc, orrery and generator share (header-only,
# CLI11 only). It sits beside the stages, not in either, so that the compiler and the runtime
# may both use it without reaching into each other or into tools/.
add_library(orrery_cli INTERFACE)
target_include_directories(orrery_cli INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(orrery_cli INTERFACE CLI11::CLI11)

# orrery_atomic_file: writing an output file whole or not at all (temp file and rename; fsync
# when asked),
# shared by orreryc, generator and orrery export.
add_library(orrery_atomic_file STATIC atomic_file.cpp)
target_include_directories(orrery_atomic_file PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(orrery_atomic_file PUBLIC orrery_common PRIVATE orrery_warnings)
