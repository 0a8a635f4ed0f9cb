# Tests: ctest + GoogleTest, every one runnable with no display and no GPU.
include(GoogleTest)

# The course material beside the project; tests that need it skip when it is absent.
get_filename_component(ORRERY_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" ABSOLUTE)

function(orrery_test name)
    add_executable(${name} ${name}.cpp ${ARGN})
    target_link_libraries(${name} PRIVATE orrery_compiler orrery_runtime orrery_animation GTest::gtest_main
                                          orrery_warnings)
    target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_compile_definitions(${name} PRIVATE
        ORRERY_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
        ORRERY_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
        ORRERY_SHARED_DIR="${ORRERY_SHARED_DIR}"
        ORRERY_TEST_TMP_DIR="${CMAKE_CURRENT_BINARY_DIR}/tmp")
    # Pixel tests must see Mesa's llvmpipe even on a machine with a GPU: its frames are
    # byte-for-byte repeatable, which the golden comparisons rely on.
    gtest_discover_tests(${name}
        PROPERTIES ENVIRONMENT
        "__EGL_VENDOR_LIBRARY_FILENAMES=/usr/share/glvnd/egl_vendor.d/50_mesa.json;MESA_SHADER_CACHE_DISABLE=true"
        DISCOVERY_TIMEOUT 60)
endfunction()

file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/tmp)

orrery_test(geometry_test)
orrery_test(model_file_test)
orrery_test(scene_reader_test)
orrery_test(blob_test)
orrery_test(cli_test)
orrery_test(render_test)
orrery_test(course_scenes_test)
orrery_test(patch_test)
orrery_test(animation_test)
orrery_test(dialect_test)
orrery_test(appearance_test)
# The command-line tests run the real binaries.
add_dependencies(cli_test orreryc orrery generator)
add_dependencies(course_scenes_test orreryc orrery generator)
