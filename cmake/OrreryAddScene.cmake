# orrery_add_scene(): compiles a scene XML into an .orb blob at build time, recompiling it
# whenever the scene or any file it reads (.3d and .patch models, textures) changes.
#
#   orrery_add_scene(<target> <scene.xml>
#                    [OUTPUT <blob.orb>]        # default: <build dir>/<scene name>.orb
#                    [OPTIONS <arg>...]         # extra orreryc arguments, e.g. --werror
#                    [ORRERYC <target-or-path>] # default: the Orrery::orreryc target
#                    [COMMENT <text>])
#
# Adds a custom command that runs orreryc with --deps, so the build tool reads back every input
# the compile used (CMake DEPFILE, Makefile and Ninja generators), and a custom target <target>
# in ALL that depends on the blob. The blob's absolute path is the target's ORRERY_BLOB
# property. A relative <scene.xml> is relative to the current source directory, a relative
# OUTPUT to the current binary directory.
#
# The installed package (find_package(Orrery)) defines Orrery::orreryc as an imported
# executable; inside Orrery's own build it is an alias of the orreryc target, so the function
# works there too once compiler/ has been added.

include_guard(GLOBAL)

if(CMAKE_VERSION VERSION_LESS 3.20)
    message(FATAL_ERROR "orrery_add_scene needs CMake 3.20 or newer (DEPFILE with Makefiles)")
endif()
# Functions record the policies in force where they are defined: DEPFILE paths are then
# rewritten for Ninja as CMP0116 says (orreryc writes absolute paths, which stay valid).
cmake_policy(SET CMP0116 NEW)

function(orrery_add_scene target scene)
    cmake_parse_arguments(PARSE_ARGV 2 arg "" "OUTPUT;ORRERYC;COMMENT" "OPTIONS")
    if(arg_UNPARSED_ARGUMENTS)
        message(FATAL_ERROR "orrery_add_scene(${target}): unknown arguments: ${arg_UNPARSED_ARGUMENTS}")
    endif()
    if(TARGET ${target})
        message(FATAL_ERROR "orrery_add_scene(${target}): a target of that name already exists")
    endif()

    set(orreryc Orrery::orreryc)
    if(arg_ORRERYC)
        set(orreryc ${arg_ORRERYC})
    elseif(NOT TARGET Orrery::orreryc)
        message(FATAL_ERROR "orrery_add_scene(${target}): no Orrery::orreryc target; call "
                            "find_package(Orrery REQUIRED) first (or, inside Orrery's build, call "
                            "it after add_subdirectory(compiler)), or pass ORRERYC")
    endif()

    get_filename_component(scene_path "${scene}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
    if(arg_OUTPUT)
        get_filename_component(output "${arg_OUTPUT}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_BINARY_DIR}")
    else()
        get_filename_component(name "${scene_path}" NAME_WE)
        set(output "${CMAKE_CURRENT_BINARY_DIR}/${name}.orb")
    endif()
    get_filename_component(output_dir "${output}" DIRECTORY)
    set(depfile "${output}.d")
    if(NOT arg_COMMENT)
        file(RELATIVE_PATH shown "${CMAKE_BINARY_DIR}" "${output}")
        set(arg_COMMENT "orreryc ${shown}")
    endif()

    # The first build has no depfile yet and runs anyway; the scene and the compiler are
    # explicit dependencies so that a lost depfile still rebuilds on their change.
    set(depends "${scene_path}")
    if(TARGET ${orreryc})
        list(APPEND depends ${orreryc})
    endif()
    add_custom_command(
        OUTPUT "${output}"
        COMMAND "${CMAKE_COMMAND}" -E make_directory "${output_dir}"
        COMMAND ${orreryc} "${scene_path}" -o "${output}" --deps "${depfile}" ${arg_OPTIONS}
        DEPENDS ${depends}
        DEPFILE "${depfile}"
        COMMENT "${arg_COMMENT}"
        VERBATIM)
    add_custom_target(${target} ALL DEPENDS "${output}")
    set_property(TARGET ${target} PROPERTY ORRERY_BLOB "${output}")
endfunction()
