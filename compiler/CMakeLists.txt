# Wavefront OBJ models (Debian's libtinyobjloader-dev: a shared library and a CMake config).
find_package(tinyobjloader CONFIG REQUIRED GLOBAL)

# orrery_compiler: XML front-end, geometry, flattening and packing (everything offline).
add_library(orrery_compiler STATIC
    ir/diagnostics.cpp
    xml/scene_reader.cpp
    xml/reader_context.cpp
    xml/shared_elements.cpp
    xml/world_reader.cpp
    xml/scene2017_reader.cpp
    xml/tag_balance.cpp
    xml/world_chunks.cpp
    geometry/mesh.cpp
    geometry/fresh_memory.cpp
    geometry/vertex_cache.cpp
    geometry/vertex_welder.cpp
    geometry/index_chunks.cpp
    geometry/face_grid.cpp
    geometry/plane.cpp
    geometry/box.cpp
    geometry/sphere.cpp
    geometry/cone.cpp
    geometry/torus.cpp
    geometry/cylinder.cpp
    geometry/ring.cpp
    geometry/bezier_patch.cpp
    geometry/primitive_spec.cpp
    geometry/model_file.cpp
    geometry/model_formats.cpp
    geometry/model_text.cpp
    geometry/obj_reader.cpp
    geometry/triangle_soup_reader.cpp
    geometry/vertexes_faces_reader.cpp
    geometry/sectioned_reader.cpp
    geometry/vertex_normals.cpp
    resolve/model_resolver.cpp
    resolve/file_search.cpp
    flatten/flatten.cpp
    flatten/camera_framing.cpp
    pack/geometry_packer.cpp
    pack/command_list.cpp
    pack/quantize.cpp
    pack/blob_writer.cpp
    cook/textures.cpp
    cook/png_decoder.cpp
    cook/jpeg_decoder.cpp
    cook/stb_image_impl.cpp
    cook/materials.cpp
    cook/skybox.cpp
    cook/texture_compression.cpp
    compile.cpp)
target_include_directories(orrery_compiler PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(orrery_compiler PRIVATE ORRERY_VERSION="${PROJECT_VERSION}")
target_link_libraries(orrery_compiler
    PUBLIC orrery_glm orrery_atomic_file orrery_common
    PRIVATE orrery_schema orrery_animation orrery_stb PNG::PNG JPEG::JPEG tinyxml2::tinyxml2 meshoptimizer::meshoptimizer
            tinyobjloader::tinyobjloader orrery_squish
            orrery_warnings)

add_executable(orreryc orreryc.cpp)
target_compile_definitions(orreryc PRIVATE ORRERY_VERSION="${PROJECT_VERSION}")
target_link_libraries(orreryc PRIVATE orrery_compiler orrery_cli orrery_warnings)

# Install: orreryc in the Orrery package (find_package(Orrery) gives Orrery::orreryc); the same
# name works in-tree for orrery_add_scene() (cmake/OrreryAddScene.cmake).
add_executable(Orrery::orreryc ALIAS orreryc)
install(TARGETS orreryc EXPORT OrreryTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
