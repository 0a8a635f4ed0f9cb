# Tests: ctest + GoogleTest, every one runnable with no display and no GPU.
include(GoogleTest)

# The course material beside the project; tests that need it skip when it is absent.
# (-DORRERY_SHARED_DIR=... points a build elsewhere, e.g. from a worktree.)
if(NOT ORRERY_SHARED_DIR)
    get_filename_component(ORRERY_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" ABSOLUTE)
endif()

set(ORRERY_TEST_ENVIRONMENT
    "__EGL_VENDOR_LIBRARY_FILENAMES=/usr/share/glvnd/egl_vendor.d/50_mesa.json"
    "MESA_SHADER_CACHE_DISABLE=true")
# The tests that draw with Mesa's llvmpipe, in their own process or in `orrery` they start:
# labelled gl. Under ASan, tools/test runs them without leak reports (only those): llvmpipe
# leaks a few blocks at exit from a driver module already unloaded, so their stacks end in
# "<unknown module>" and no suppression can name them.
set(ORRERY_GL_TESTS appearance_test cli_test compressed_render_test course_animation_test
    course_scenes_test conformance_time_test extensions_render_test fidelity_test quantize_test
    render_test student_project_test viewer_test picking_test syscalls_test camera_xml_test
    debug_views_test gl_debug_test reference_overlay_test
    debug_drawing_test reference_pass_test soft_spot_test)

function(orrery_test name)
    add_executable(${name} ${name}.cpp ${ARGN})
    target_link_libraries(${name} PRIVATE orrery_compiler orrery_animation GTest::gtest_main
                                          orrery_stb_image_write orrery_warnings)
    if(ORRERY_RUNTIME)
        target_link_libraries(${name} PRIVATE orrery_runtime)
    endif()
    target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_compile_definitions(${name} PRIVATE
        ORRERY_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
        ORRERY_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
        ORRERY_SHARED_DIR="${ORRERY_SHARED_DIR}"
        ORRERY_TEST_TMP_DIR="${CMAKE_CURRENT_BINARY_DIR}/tmp")
    # Pixel tests must see Mesa's llvmpipe even on a machine with a GPU: its frames are
    # byte-for-byte repeatable, which the golden comparisons rely on.
    set(labels unit)
    if(name IN_LIST ORRERY_GL_TESTS)
        set(labels gl)
    endif()
    gtest_discover_tests(${name}
        TEST_PREFIX "${name}."
        PROPERTIES LABELS "${labels}" ENVIRONMENT
        "${ORRERY_TEST_ENVIRONMENT}"
        DISCOVERY_TIMEOUT 60)
endfunction()

file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/tmp)

# The compiler side: these need no GL and build with -DORRERY_RUNTIME=OFF too.
orrery_test(result_test)
orrery_test(geometry_test)
orrery_test(model_file_test)
orrery_test(model_formats_test)
orrery_test(student_model_formats_test)
orrery_test(scene_reader_test)
orrery_test(patch_test)
orrery_test(leniency_test)
orrery_test(scene_files_test)
orrery_test(limits_test)
orrery_test(texture_compression_test)
target_link_libraries(texture_compression_test PRIVATE orrery_squish)
add_dependencies(scene_files_test orreryc)

# The compiler side builds on a machine without the runtime's development packages: a scratch
# -DORRERY_RUNTIME=OFF build with GL, EGL, epoxy, GLFW, ImGui and tinygltf hidden from CMake
# and pkg-config (tools/check_compiler_only). Not under the sanitizers: it checks the build,
# and one run of it is enough.
add_test(NAME compiler_builds_without_runtime
         COMMAND ${PROJECT_SOURCE_DIR}/tools/check_compiler_only
                 ${CMAKE_CURRENT_BINARY_DIR}/compiler_only)
set_tests_properties(compiler_builds_without_runtime PROPERTIES
    TIMEOUT 1200
    LABELS "build;no_asan")

# Everything below draws, reads blobs or runs `orrery`: built only with the runtime.
if(NOT ORRERY_RUNTIME)
    return()
endif()

orrery_test(blob_test)
orrery_test(cli_test)
orrery_test(render_test)
orrery_test(course_scenes_test)
orrery_test(animation_test)
orrery_test(dialect_test)
orrery_test(student_project_test)
orrery_test(appearance_test)
target_link_libraries(appearance_test PRIVATE PNG::PNG JPEG::JPEG)
orrery_test(fidelity_test)
orrery_test(viewer_test)
orrery_test(inspector_test)
orrery_test(picking_test)
orrery_test(camera_xml_test)
add_dependencies(camera_xml_test orrery)
orrery_test(debug_views_test)
orrery_test(reference_overlay_test)
add_dependencies(reference_overlay_test orrery)
orrery_test(reference_pass_test)
target_link_libraries(reference_pass_test PRIVATE orrery_reference)
orrery_test(debug_drawing_test)
orrery_test(soft_spot_test)
target_link_libraries(soft_spot_test PRIVATE nlohmann_json::nlohmann_json)
orrery_test(course_animation_test)
orrery_test(course_align_test)
orrery_test(extensions_render_test)
orrery_test(quantize_test)
orrery_test(output_faults_test)
orrery_test(reload_test)
orrery_test(syscalls_test)
orrery_test(compressed_render_test)
orrery_test(gltf_export_test)
target_link_libraries(gltf_export_test PRIVATE orrery_export TinyGLTF::TinyGLTF orrery_squish
                                               orrery_stb_image_write)
add_dependencies(gltf_export_test orrery)
orrery_test(gl_debug_test)
target_link_libraries(gl_debug_test PRIVATE PkgConfig::EPOXY)
add_dependencies(gl_debug_test orreryc orrery)
orrery_test(scene_names_test)
target_link_libraries(scene_names_test PRIVATE orrery_export TinyGLTF::TinyGLTF
                                               nlohmann_json::nlohmann_json)
orrery_test(gltf_compression_test)
target_link_libraries(gltf_compression_test PRIVATE orrery_export TinyGLTF::TinyGLTF
                                                    meshoptimizer::meshoptimizer)
add_dependencies(gltf_compression_test orrery)
orrery_test(html_page_test)
target_link_libraries(html_page_test PRIVATE orrery_export orrery_web_bundle ZLIB::ZLIB)
add_dependencies(html_page_test orrery)
# viewer_test checks the window's key codes too (view/glfw_keys.h, in orrery_viewer).
target_link_libraries(viewer_test PRIVATE orrery_viewer)
add_dependencies(viewer_test orreryc orrery)
# The command-line tests run the real binaries.
add_dependencies(cli_test orreryc orrery generator)
add_dependencies(syscalls_test orreryc orrery generator)
add_dependencies(course_scenes_test orreryc orrery generator)

# Conformance: the scoring functions on synthetic images, then the course's 2022/23 tests
# compiled, rendered and scored against their screenshots. The run fails only when a test does
# not compile or render; its scores are recorded in conformance/, not asserted. It skips when
# the course material is absent.
orrery_test(conformance_scores_test)
target_link_libraries(conformance_scores_test PRIVATE orrery_conformance_lib)
# The time search: a synthetic animated scene found at the time it was rendered, and test_3_1
# with the course's align at the time that fits its screenshot.
orrery_test(conformance_time_test)
target_link_libraries(conformance_time_test PRIVATE orrery_conformance_lib)
# orrery_conformance --compare, which the browser tests (tests/web/) score screenshots with.
orrery_test(image_compare_test)
target_link_libraries(image_compare_test PRIVATE orrery_conformance_lib
                                         nlohmann_json::nlohmann_json)
add_dependencies(image_compare_test orrery_conformance)
add_test(NAME conformance_2022_23
    COMMAND bash -c "[ -d \"$1\" ] || { echo \"$1: absent, skipping\"; exit 77; }; exec \"$0\" \"$1\" -o \"$2\""
            $<TARGET_FILE:orrery_conformance> ${ORRERY_SHARED_DIR}/uminho/2022-23
            ${CMAKE_CURRENT_BINARY_DIR}/conformance)
set_tests_properties(conformance_2022_23 PROPERTIES
    SKIP_RETURN_CODE 77
    TIMEOUT 600
    LABELS gl
    ENVIRONMENT "${ORRERY_TEST_ENVIRONMENT}")

# The page `orrery export` writes, in headless Chromium through puppeteer-core (tests/web/,
# node scripts; tools/setup installs node, chromium and web/node_modules). web_scenes compiles,
# exports and renders every scene they open into web/ here once; each test then runs one
# browser, one at a time (RESOURCE_LOCK: SwiftShader draws on the CPU). They skip (77) without
# node, chromium or web/node_modules, and web_look_course without ../shared. Not under the
# sanitizers: what they check is the page, and the C++ they run is tested there already. With
# -DORRERY_WEB=OFF orrery writes no page, and they are left out.
if(ORRERY_WEB)
    set(ORRERY_WEB_ENVIRONMENT ${ORRERY_TEST_ENVIRONMENT}
        "ORRERY_BIN_DIR=${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
        "ORRERY_WEB_WORK=${CMAKE_CURRENT_BINARY_DIR}/web"
        "ORRERY_SHARED_DIR=${ORRERY_SHARED_DIR}")
    function(orrery_web_test name script)
        add_test(NAME ${name}
            COMMAND bash -c "command -v node >/dev/null || { echo 'no node, skipping'; exit 77; }; exec node \"$@\""
                    web_test ${CMAKE_CURRENT_SOURCE_DIR}/web/${script} ${ARGN})
        set_tests_properties(${name} PROPERTIES
            SKIP_RETURN_CODE 77
            TIMEOUT 600
            LABELS "web;no_asan"
            ENVIRONMENT "${ORRERY_WEB_ENVIRONMENT}")
    endfunction()
    orrery_web_test(web_scenes prepare_scenes.mjs)
    set_tests_properties(web_scenes PROPERTIES FIXTURES_SETUP web_scenes)
    foreach(test IN ITEMS
            "web_look_demo look_test.mjs demo"
            "web_look_wireframe look_test.mjs wireframe"
            "web_look_soft_spot look_test.mjs soft_spot"
            "web_look_course look_test.mjs course"
            "web_controls controls_test.mjs"
            "web_served_page served_page_test.mjs"
            "web_gltf_validation gltf_validation_test.mjs")
        separate_arguments(args UNIX_COMMAND "${test}")
        orrery_web_test(${args})
        list(GET args 0 name)
        set_tests_properties(${name} PROPERTIES FIXTURES_REQUIRED web_scenes RESOURCE_LOCK chromium)
    endforeach()
endif()

# The installed CMake package: this build tree installed into a scratch prefix, then
# tests/cmake_example built against it (find_package(Orrery), orrery_add_scene()) and rebuilt
# after touching a model and a texture, and once with no change (docs/build-integration.md).
add_test(NAME cmake_package_example
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cmake_package_test.sh ${CMAKE_BINARY_DIR}
            ${CMAKE_COMMAND})
set_tests_properties(cmake_package_example PROPERTIES TIMEOUT 180)

# The runtime's dependency rule, checked on the binary itself.
add_test(NAME runtime_links_no_compiler_code
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/runtime_links_test.sh $<TARGET_FILE:orrery>)
# orrery_runtime links no windowing library: a test that links it without orrery_viewer needs
# no libglfw, while `orrery` (the viewer) does, which shows that readelf read the right thing.
add_test(NAME runtime_links_no_glfw
         COMMAND bash -c "! readelf -d \"$0\" | grep -q 'NEEDED.*libglfw' && readelf -d \"$1\" | grep -q 'NEEDED.*libglfw'"
                 $<TARGET_FILE:render_test> $<TARGET_FILE:orrery>)
