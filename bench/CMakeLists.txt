# Benchmarks (Google Benchmark). Results and the commands that reproduce them are in
# docs/BENCHMARKS.md; nothing here is asserted by a test.
# Vertex-cache quality of the emitted meshes against meshoptimizer's (bench/dense_geometry).
add_executable(orrery_geometry_quality geometry_quality.cpp)
target_link_libraries(orrery_geometry_quality PRIVATE orrery_compiler orrery_warnings)

# BC1/BC3 compression, range fit against cluster fit, on any images (docs/BENCHMARKS.md).
add_executable(orrery_texture_bench texture_compression_bench.cpp)
target_link_libraries(orrery_texture_bench PRIVATE orrery_compiler orrery_cli orrery_warnings)

# The floor of any tinyxml2 reader: Parse of a whole file, a fresh XMLDocument each run, built
# -O2 against the system libtinyxml2 and nothing of ours (tools/bench, bench/many_groups).
add_executable(orrery_parse_floor parse_floor.cpp)
target_link_libraries(orrery_parse_floor PRIVATE tinyxml2::tinyxml2 orrery_warnings)
target_compile_options(orrery_parse_floor PRIVATE -O2)

# The rest draws: built only with the runtime (ORRERY_RUNTIME).
if(NOT ORRERY_RUNTIME)
    return()
endif()

add_executable(orrery_bench pipeline_bench.cpp)
target_link_libraries(orrery_bench PRIVATE orrery_compiler orrery_runtime benchmark::benchmark
                                           PkgConfig::EPOXY orrery_warnings)
target_compile_definitions(orrery_bench PRIVATE ORRERY_BENCH_TMP_DIR="${CMAKE_CURRENT_BINARY_DIR}"
                                               ORRERY_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Start-up against its floor (docs/BENCHMARKS.md, loading and frame cost): runs orrery itself.
add_executable(orrery_start_floor start_floor.cpp)
target_link_libraries(orrery_start_floor PRIVATE orrery_runtime orrery_cli PkgConfig::EPOXY orrery_warnings)
target_compile_definitions(orrery_start_floor PRIVATE ORRERY_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
                                                      ORRERY_BENCH_TMP_DIR="${CMAKE_CURRENT_BINARY_DIR}")
add_dependencies(orrery_start_floor orrery)

# CPU per frame against static models and animated nodes, and GPU culling (docs/BENCHMARKS.md).
add_executable(orrery_frame_bench frame_cost_bench.cpp)
target_link_libraries(orrery_frame_bench PRIVATE orrery_compiler orrery_runtime benchmark::benchmark
                                                 PkgConfig::EPOXY orrery_warnings)
target_compile_definitions(orrery_frame_bench PRIVATE ORRERY_BENCH_TMP_DIR="${CMAKE_CURRENT_BINARY_DIR}")
