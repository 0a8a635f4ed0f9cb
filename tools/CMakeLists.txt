# generator: the course's model tool, sharing the compiler's tessellation.
add_executable(generator generator.cpp)
target_compile_definitions(generator PRIVATE ORRERY_VERSION="${PROJECT_VERSION}")
target_link_libraries(generator PRIVATE orrery_compiler orrery_cli orrery_warnings)
# Install: the model tool in the Orrery package (Orrery::generator).
add_executable(Orrery::generator ALIAS generator)
install(TARGETS generator EXPORT OrreryTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# texgen: the demo's procedural textures (stb_perlin), written into textures/.
add_executable(texgen texgen.cpp)
target_compile_definitions(texgen PRIVATE ORRERY_VERSION="${PROJECT_VERSION}")
target_link_libraries(texgen PRIVATE orrery_cli orrery_glm orrery_stb_image_write orrery_warnings)

# The rest renders: built only with the runtime (ORRERY_RUNTIME).
if(NOT ORRERY_RUNTIME)
    return()
endif()

# orrery_conformance: every course test compiled, rendered and scored against its reference
# screenshot (tools/conformance runs it). The scoring is a library so that its tests link it.
add_library(orrery_conformance_lib STATIC
    orrery_conformance/image_io.cpp
    orrery_conformance/reference_files.cpp
    orrery_conformance/image_compare.cpp
    orrery_conformance/composite.cpp
    orrery_conformance/report_writer.cpp
    orrery_conformance/time_search.cpp
    orrery_conformance/timed_frames.cpp)
target_include_directories(orrery_conformance_lib
    PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/orrery_conformance)
target_link_libraries(orrery_conformance_lib
    PUBLIC orrery_runtime orrery_reference
    PRIVATE orrery_compiler nlohmann_json::nlohmann_json orrery_warnings)

add_executable(orrery_conformance orrery_conformance/conformance_main.cpp)
target_compile_definitions(orrery_conformance PRIVATE ORRERY_VERSION="${PROJECT_VERSION}")
target_link_libraries(orrery_conformance
    PRIVATE orrery_conformance_lib orrery_compiler orrery_runtime orrery_stb orrery_cli
            orrery_warnings)
