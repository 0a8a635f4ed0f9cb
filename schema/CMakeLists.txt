# orrery_schema: runs flatc on orrery.fbs at build time; both compiler and runtime include
# the generated orrery_generated.h through this target and nothing else.
set(_generated ${CMAKE_CURRENT_BINARY_DIR}/include/orrery_generated.h)
add_custom_command(
    OUTPUT ${_generated}
    COMMAND flatbuffers::flatc --cpp --scoped-enums -o ${CMAKE_CURRENT_BINARY_DIR}/include
            ${CMAKE_CURRENT_SOURCE_DIR}/orrery.fbs
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/orrery.fbs flatbuffers::flatc
    COMMENT "flatc orrery.fbs"
    VERBATIM)
add_custom_target(orrery_schema_generate DEPENDS ${_generated})

add_library(orrery_schema INTERFACE)
add_dependencies(orrery_schema orrery_schema_generate)
target_include_directories(orrery_schema INTERFACE ${CMAKE_CURRENT_BINARY_DIR}/include
                                                   ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(orrery_schema INTERFACE flatbuffers::flatbuffers)

# orrery_animation: the meaning of the blob's animation ops, linked by compiler and runtime.
add_library(orrery_animation STATIC animation.cpp course_align.cpp)
target_include_directories(orrery_animation PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(orrery_animation PUBLIC orrery_glm PRIVATE orrery_warnings)

# orrery_gpu_contract: gpu_contract.h, the numbers the blob's writer, its verifier and the
# renderer's C++ and GLSL share; header-only, for targets whose public headers name them.
add_library(orrery_gpu_contract INTERFACE)
target_include_directories(orrery_gpu_contract INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
