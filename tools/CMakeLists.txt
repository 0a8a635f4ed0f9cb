# Shared command-line conventions (header-only).
add_library(orrery_cli INTERFACE)
target_include_directories(orrery_cli INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/cli)
target_link_libraries(orrery_cli INTERFACE CLI11::CLI11)

# generator: the course's model tool, sharing the compiler's tessellation.
add_executable(generator generator.cpp)
target_compile_definitions(generator PRIVATE ORRERY_VERSION="${PROJECT_VERSION}")
target_link_libraries(generator PRIVATE orrery_compiler orrery_cli orrery_warnings)
