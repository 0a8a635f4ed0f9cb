# Fuzz targets (docs/fuzzing.md): one LLVMFuzzerTestOneInput per file, <target>_fuzzer.cpp.
#
# ORRERY_FUZZ=ON (clang; tools/fuzz): each is linked with libFuzzer as bin/<target>_fuzzer,
# every library instrumented by the root CMakeLists.txt (-fsanitize=fuzzer-no-link,address,
# undefined). Otherwise (the normal build, gcc): each is linked with replay_main.cpp as
# bin/<target>_replay, and ctest replays tests/fuzz/corpus/<target>/ and
# tests/fuzz/regressions/<target>/ through it.
set(ORRERY_FUZZ_DATA ${PROJECT_SOURCE_DIR}/tests/fuzz)

# orrery_fuzz_target(NAME [SEEDS corpus-folder] LIBRARIES...): SEEDS names the folder of
# tests/fuzz/corpus/ it starts from, when not its own (tools/fuzz has the same mapping).
function(orrery_fuzz_target name)
    cmake_parse_arguments(PARSE_ARGV 1 _fuzz "" "SEEDS" "")
    set(_seeds ${name})
    if(_fuzz_SEEDS)
        set(_seeds ${_fuzz_SEEDS})
    endif()
    if(ORRERY_FUZZ)
        add_executable(${name}_fuzzer ${name}_fuzzer.cpp)
        target_link_options(${name}_fuzzer PRIVATE -fsanitize=fuzzer)
        set(_exe ${name}_fuzzer)
    else()
        add_executable(${name}_replay ${name}_fuzzer.cpp replay_main.cpp)
        set(_exe ${name}_replay)
        if(ORRERY_BUILD_TESTS)
            add_test(NAME fuzz_replay.${name}
                     COMMAND ${name}_replay ${ORRERY_FUZZ_DATA}/corpus/${_seeds}
                             ${ORRERY_FUZZ_DATA}/regressions/${name})
            # A hang is a failure too (the whole replay takes well under a second).
            set_tests_properties(fuzz_replay.${name} PROPERTIES TIMEOUT 120)
        endif()
    endif()
    target_include_directories(${_exe} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(${_exe} PRIVATE ${_fuzz_UNPARSED_ARGUMENTS} orrery_warnings)
endfunction()

orrery_fuzz_target(xml orrery_compiler)
orrery_fuzz_target(model3d orrery_compiler)
orrery_fuzz_target(patch orrery_compiler)
orrery_fuzz_target(course_name orrery_compiler)
orrery_fuzz_target(image orrery_compiler)

# The blob and glTF targets need the runtime: built only with ORRERY_RUNTIME.
if(NOT ORRERY_RUNTIME)
    return()
endif()
orrery_fuzz_target(blob orrery_runtime)
orrery_fuzz_target(gltf_export SEEDS blob orrery_export orrery_runtime)
