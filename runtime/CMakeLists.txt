# orrery_stb_image_write: the one copy of stb_image_write, for the glTF export's embedded PNGs,
# texgen and the tests' images (the runtime's own PNGs go through libpng).
add_library(orrery_stb_image_write STATIC headless/stb_image_write_impl.cpp)
target_link_libraries(orrery_stb_image_write PUBLIC orrery_stb)

# The rest needs GL, EGL, epoxy, GLFW, ImGui and tinygltf: built only with ORRERY_RUNTIME.
if(NOT ORRERY_RUNTIME)
    return()
endif()

# orrery_runtime: blob mapping and verification, GL upload and replay, cameras, headless and
# the viewer's controls as plain data. Links no compiler code, no XML parser, no image decoder
# and no windowing library (orrery_viewer below owns the window).
add_library(orrery_runtime STATIC
    blob/mapped_file.cpp
    blob/blob_verifier.cpp
    blob/texture_verifier.cpp
    anim/curve_op.cpp
    anim/node_animator.cpp
    gl/gl_handles.cpp
    gl/shaders.cpp
    gl/textures.cpp
    gl/scene_buffers.cpp
    gl/sky_pass.cpp
    gl/cull_pass.cpp
    gl/picking_pass.cpp
    gl/debug_views.cpp
    gl/debug_lines.cpp
    gl/lights_view.cpp
    gl/frames_view.cpp
    gl/model_axes_view.cpp
    gl/renderer.cpp
    gl/reference_pass.cpp
    gl/gpu_timer.cpp
    gl/gl_debug.cpp
    headless/egl_context.cpp
    headless/render_image.cpp
    headless/frame_bench.cpp
    headless/png_writer.cpp
    info/blob_info.cpp
    text/utf8_text.cpp
    view/camera.cpp
    view/camera_xml.cpp
    view/xml_elements.cpp
    view/viewer_controls.cpp
    view/text_overlay.cpp
    view/blob_watcher.cpp
    view/inspector_model.cpp)
target_include_directories(orrery_runtime PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(orrery_runtime
    PUBLIC orrery_schema orrery_animation orrery_glm orrery_common
    PRIVATE PkgConfig::EPOXY orrery_stb PNG::PNG nlohmann_json::nlohmann_json orrery_warnings)

# orrery_reference: a reference screenshot over a frame and the conformance scores, for `orrery
# render|view --reference` (orrery and its viewer library) and the conformance tool. It decodes
# the one image the orrery binary reads (libpng); orrery_runtime does not link it.
add_library(orrery_reference STATIC
    reference/reference_crop.cpp
    reference/image_scores.cpp
    reference/reference_overlay.cpp)
target_link_libraries(orrery_reference
    PUBLIC orrery_runtime
    PRIVATE PNG::PNG orrery_warnings)

# orrery_viewer: the window (GLFW, and its key codes as the controls' keys), the inspector
# panel (Dear ImGui) and the reference overlay with its live score (orrery_reference). GLFW and
# ImGui are linked here only: never into orrery_runtime, `orrery render` or the tests that draw
# headless.
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
add_library(orrery_viewer STATIC view/viewer.cpp view/glfw_keys.cpp view/inspector_panel.cpp
                                 view/reference_view.cpp)
target_include_directories(orrery_viewer SYSTEM PRIVATE ${IMGUI_INCLUDE_DIRS})
target_link_libraries(orrery_viewer
    PUBLIC orrery_runtime
    PRIVATE PkgConfig::EPOXY glfw ${IMGUI_LINK_LIBRARIES} ${CMAKE_DL_LIBS} orrery_cli
            orrery_reference orrery_warnings)

# orrery_export: `orrery export`, a blob as glTF 2.0 (runtime/export/gltf_export.h). Its own
# library so that the runtime library does not depend on tinygltf (Debian's libtinygltf-dev,
# a shared library) or on libsquish, which decodes S3TC textures for it.
add_library(orrery_export STATIC
    export/gltf_export.cpp
    export/gltf_transforms.cpp
    export/gltf_meshes.cpp
    export/gltf_materials.cpp
    export/gltf_nodes.cpp
    export/gltf_animation.cpp
    export/gltf_uri.cpp
    export/gltf_meshopt.cpp
    export/gltf_json.cpp)
target_include_directories(orrery_export PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(orrery_export
    PUBLIC orrery_runtime
    PRIVATE TinyGLTF::TinyGLTF meshoptimizer::meshoptimizer orrery_squish orrery_stb_image_write orrery_atomic_file
            orrery_warnings)
# The web page export (export/html_page.h): the glb gzip'd with zlib, the sky's faces as PNGs.
find_package(ZLIB REQUIRED)
target_sources(orrery_export PRIVATE export/html_page.cpp export/page_encoding.cpp
                                     export/sky_faces.cpp)
target_link_libraries(orrery_export PRIVATE ZLIB::ZLIB)

# orrery_web_bundle: the page's script and style, bundled from web/ at build time
# (cmake/OrreryWebBundle.cmake; -DORRERY_WEB=OFF builds orrery without them).
include(${PROJECT_SOURCE_DIR}/cmake/OrreryWebBundle.cmake)

add_executable(orrery orrery.cpp)
target_compile_definitions(orrery PRIVATE ORRERY_VERSION="${PROJECT_VERSION}")
target_link_libraries(orrery PRIVATE orrery_viewer orrery_runtime orrery_reference orrery_export
                             orrery_web_bundle orrery_cli orrery_warnings)

# Install: the viewer in the Orrery package (Orrery::orrery).
add_executable(Orrery::orrery ALIAS orrery)
install(TARGETS orrery EXPORT OrreryTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
