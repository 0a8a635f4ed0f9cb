# Wavefront OBJ models (Debian's libtinyobjloader-dev: a shared library and a CMake config).
find_package(tinyobjloader CONFIG REQUIRED GLOBAL)

# orrery_compiler: the stages (xml, resolve with model_files, tessellate, cook, flatten, pack)
# and compile.cpp, which runs them in order (everything offline).
add_library(orrery_compiler STATIC
    ir/diagnostics.cpp
    xml/scene_reader.cpp
    xml/reader_context.cpp
    xml/shared_elements.cpp
    xml/light_elements.cpp
    xml/generator_element.cpp
    xml/world_reader.cpp
    xml/scene2017_reader.cpp
    xml/tag_balance.cpp
    ir/mesh.cpp
    resolve/model_resolver.cpp
    resolve/file_search.cpp
    model_files/model_file.cpp
    model_files/model_formats.cpp
    model_files/model_text.cpp
    model_files/obj_reader.cpp
    model_files/triangle_soup_reader.cpp
    model_files/vertexes_faces_reader.cpp
    model_files/sectioned_reader.cpp
    model_files/index_line_reader.cpp
    model_files/comma_triples_reader.cpp
    model_files/xml_model_reader.cpp
    model_files/float_dump_reader.cpp
    model_files/vertex_normals.cpp
    tessellate/tessellate.cpp
    tessellate/vertex_cache.cpp
    tessellate/vertex_welder.cpp
    tessellate/face_grid.cpp
    tessellate/plane.cpp
    tessellate/box.cpp
    tessellate/sphere.cpp
    tessellate/cone.cpp
    tessellate/torus.cpp
    tessellate/cylinder.cpp
    tessellate/ring.cpp
    tessellate/bezier_patch.cpp
    tessellate/primitive_spec.cpp
    flatten/flatten.cpp
    flatten/camera_framing.cpp
    pack/geometry_packer.cpp
    pack/index_chunks.cpp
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
    PUBLIC orrery_glm orrery_atomic_file orrery_common orrery_gpu_contract
    PRIVATE orrery_schema orrery_animation orrery_stb PNG::PNG JPEG::JPEG orrery_cli tinyxml2::tinyxml2
            meshoptimizer::meshoptimizer
            tinyobjloader::tinyobjloader orrery_squish
            orrery_warnings)

add_executable(orreryc orreryc.cpp)
target_compile_definitions(orreryc PRIVATE ORRERY_VERSION="${PROJECT_VERSION}")
target_link_libraries(orreryc PRIVATE orrery_compiler orrery_cli orrery_warnings)

# Install: orreryc in the Orrery package (find_package(Orrery) gives Orrery::orreryc); the same
# name works in-tree for orrery_add_scene() (cmake/OrreryAddScene.cmake).
add_executable(Orrery::orreryc ALIAS orreryc)
install(TARGETS orreryc EXPORT OrreryTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
