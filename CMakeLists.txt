cmake_minimum_required(VERSION 3.25)
project(Orrery VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

option(ORRERY_WERROR "Treat warnings in Orrery's own code as errors" OFF)
option(ORRERY_BUILD_TESTS "Build the test suite" ON)
option(ORRERY_BUILD_BENCHMARKS "Build the benchmarks" ON)
# OFF: the compiler side alone (orreryc, generator, texgen and the tests, benchmarks and fuzz
# targets that need no GL), buildable on a machine without the GL, EGL, epoxy, GLFW, ImGui or
# tinygltf development packages; none of them is looked for (tools/check_compiler_only).
option(ORRERY_RUNTIME "Build the runtime (orrery, GL, windowing and glTF export)" ON)
option(ORRERY_FUZZ "Build the libFuzzer targets (clang; tools/fuzz, docs/fuzzing.md)" OFF)
if(ORRERY_FUZZ)
    if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
        message(FATAL_ERROR "ORRERY_FUZZ needs clang (CMAKE_CXX_COMPILER=clang++)")
    endif()
    # Everything is instrumented for coverage and checked; fuzz/ links libFuzzer itself.
    add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                        -fno-omit-frame-pointer)
    add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=all)
endif()

include(${PROJECT_SOURCE_DIR}/cmake/OrrerySanitize.cmake)

# Warnings for our own targets only; third-party headers come in as SYSTEM.
add_library(orrery_warnings INTERFACE)
target_compile_options(orrery_warnings INTERFACE -Wall -Wextra -Wshadow -Wnon-virtual-dtor)
if(ORRERY_WERROR)
    target_compile_options(orrery_warnings INTERFACE -Werror)
endif()

find_package(flatbuffers CONFIG REQUIRED NAMES flatbuffers FlatBuffers)
find_package(tinyxml2 CONFIG REQUIRED)
find_package(glm CONFIG REQUIRED)
find_package(meshoptimizer CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(PkgConfig REQUIRED)
# The runtime's packages, looked for only when the runtime is built. tinygltf (Debian's
# libtinygltf-dev: a shared library and a CMake config) is for orrery export only.
if(ORRERY_RUNTIME)
    find_package(TinyGLTF REQUIRED)
    find_package(glfw3 3.3 REQUIRED)
    find_package(OpenGL REQUIRED COMPONENTS EGL OpenGL)
    pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
endif()
# libsquish (Debian's libsquish-dev): BC1/BC3 texture compression, in the compiler only.
# Debian's libsquish.pc has an empty prefix (Cflags -I/include), which makes pkg-config's
# IMPORTED_TARGET fail to generate ("non-existent path"): the library is pkg-config's full
# path, the header is found where it lies and included as SYSTEM.
pkg_check_modules(SQUISH REQUIRED libsquish)
find_path(SQUISH_INCLUDE_DIR squish.h REQUIRED)
add_library(orrery_squish INTERFACE)
target_include_directories(orrery_squish SYSTEM INTERFACE ${SQUISH_INCLUDE_DIR})
target_link_libraries(orrery_squish INTERFACE ${SQUISH_LINK_LIBRARIES})
find_path(STB_INCLUDE_DIR stb_image_write.h PATH_SUFFIXES stb REQUIRED)
# The trusted image and JSON libraries (Debian's libpng-dev, libjpeg62-turbo-dev and
# nlohmann-json3-dev): PNG and JPEG in and out, `orrery info --json` and the conformance report.
find_package(PNG REQUIRED)
find_package(JPEG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

add_library(orrery_stb INTERFACE)
target_include_directories(orrery_stb SYSTEM INTERFACE ${STB_INCLUDE_DIR})

# GLM is header-only; its headers are third-party and must not raise our warnings.
add_library(orrery_glm INTERFACE)
target_link_libraries(orrery_glm INTERFACE glm::glm)
get_target_property(_glm_inc glm::glm INTERFACE_INCLUDE_DIRECTORIES)
if(_glm_inc)
    target_include_directories(orrery_glm SYSTEM INTERFACE ${_glm_inc})
endif()
target_compile_definitions(orrery_glm INTERFACE GLM_FORCE_XYZW_ONLY GLM_ENABLE_EXPERIMENTAL)

# Install layout, and orrery_add_scene() for Orrery's own scenes (the installed package gives
# the same function; see docs/build-integration.md).
include(GNUInstallDirs)
include(${PROJECT_SOURCE_DIR}/cmake/OrreryAddScene.cmake)

add_subdirectory(common)
add_subdirectory(cli)
add_subdirectory(schema)
add_subdirectory(compiler)
add_subdirectory(runtime)
add_subdirectory(tools)

if(ORRERY_BUILD_TESTS)
    enable_testing()
endif()
add_subdirectory(fuzz)
if(ORRERY_BUILD_TESTS)
    find_package(GTest REQUIRED)
    add_subdirectory(tests)
endif()
if(ORRERY_BUILD_BENCHMARKS)
    find_package(benchmark CONFIG)
    if(benchmark_FOUND)
        add_subdirectory(bench)
    endif()
endif()

# The installable CMake package: bin/orreryc, bin/generator, bin/orrery (with the runtime) and
# lib/cmake/Orrery/ (OrreryConfig.cmake, its version file, the exported tools and
# orrery_add_scene()). Another project: find_package(Orrery REQUIRED), CMAKE_PREFIX_PATH=prefix.
include(CMakePackageConfigHelpers)
set(ORRERY_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/Orrery)
configure_package_config_file(cmake/OrreryConfig.cmake.in
    ${CMAKE_CURRENT_BINARY_DIR}/OrreryConfig.cmake
    INSTALL_DESTINATION ${ORRERY_INSTALL_CMAKEDIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/OrreryConfigVersion.cmake
    VERSION ${PROJECT_VERSION}
    COMPATIBILITY SameMinorVersion)
install(EXPORT OrreryTargets
    NAMESPACE Orrery::
    DESTINATION ${ORRERY_INSTALL_CMAKEDIR})
install(FILES
    ${CMAKE_CURRENT_BINARY_DIR}/OrreryConfig.cmake
    ${CMAKE_CURRENT_BINARY_DIR}/OrreryConfigVersion.cmake
    cmake/OrreryAddScene.cmake
    DESTINATION ${ORRERY_INSTALL_CMAKEDIR})
