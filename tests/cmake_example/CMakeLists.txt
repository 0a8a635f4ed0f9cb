# A project outside Orrery that compiles a scene at build time with the installed package:
#   cmake -S tests/cmake_example -B build-example -DCMAKE_PREFIX_PATH=<Orrery's install prefix>
#   cmake --build build-example        # writes build-example/blobs/scene.orb
# Editing scene.xml, ground.3d or checker.png recompiles the blob; nothing else does.
# tests/cmake_package_test.sh builds it against a fresh install (ctest: cmake_package_example).
cmake_minimum_required(VERSION 3.25)
project(OrreryExample LANGUAGES NONE)

find_package(Orrery 0.1 REQUIRED)

orrery_add_scene(example_scene scene.xml OUTPUT blobs/scene.orb)
