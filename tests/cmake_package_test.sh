#!/usr/bin/env bash
# The installed CMake package, end to end: installs an Orrery build tree into a scratch prefix,
# builds tests/cmake_example against it with find_package(Orrery) and orrery_add_scene(), and
# checks that the blob is rebuilt when a model or a texture changes and only then.
#
# Usage: tests/cmake_package_test.sh BUILD_DIR [CMAKE]
# BUILD_DIR is a built Orrery tree (ctest passes its own); CMAKE defaults to cmake on PATH.
# Runs once per generator available: Unix Makefiles, and Ninja when ninja is installed.
set -euo pipefail

build=$(cd "${1:?usage: $0 BUILD_DIR [CMAKE]}" && pwd)
cmake=${2:-cmake}
here=$(cd "$(dirname "$0")" && pwd)
# Under the build tree rather than /tmp: the installed tools must be executable there.
work=$build/tests/cmake_package
rm -rf "$work"
mkdir -p "$work"

fail() { echo "FAIL: $*" >&2; exit 1; }
mtime() { stat -c '%.9Y' "$1"; }

echo "== install $build -> $work/prefix"
"$cmake" --install "$build" --prefix "$work/prefix" >"$work/install.log" ||
    { cat "$work/install.log"; fail "cmake --install"; }
for f in bin/orreryc bin/orrery bin/generator \
         lib/cmake/Orrery/OrreryConfig.cmake lib/cmake/Orrery/OrreryConfigVersion.cmake \
         lib/cmake/Orrery/OrreryAddScene.cmake; do
    [ -e "$work/prefix/$f" ] || fail "not installed: $f"
done

generators=("Unix Makefiles")
command -v ninja >/dev/null && generators+=("Ninja")

for generator in "${generators[@]}"; do
    tag=${generator// /_}
    src=$work/src-$tag       # a copy, so that touching its inputs leaves the checkout alone
    bld=$work/build-$tag
    cp -R "$here/cmake_example" "$src"
    orb=$bld/blobs/scene.orb

    echo "== $generator: configure and build"
    "$cmake" -S "$src" -B "$bld" -G "$generator" -DCMAKE_PREFIX_PATH="$work/prefix" \
        >"$work/configure-$tag.log" || { cat "$work/configure-$tag.log"; fail "configure"; }
    "$cmake" --build "$bld" || fail "$generator: first build"
    [ -f "$orb" ] || fail "$generator: no $orb"
    magic=$(head -c 12 "$orb" | tail -c 4)
    [ "$magic" = "ORB0" ] || fail "$generator: $orb is not a blob (bytes 8..12: '$magic')"
    for input in scene.xml ground.3d checker.png; do
        grep -q "$input" "$orb.d" || fail "$generator: depfile lacks $input"
    done

    # Each input in turn: changing it must recompile (the texture is known only from the
    # depfile); the sleep keeps the new timestamp clear of the blob's.
    for input in ground.3d checker.png; do
        before=$(mtime "$orb")
        sleep 1
        touch "$src/$input"
        echo "== $generator: touched $input, rebuild"
        "$cmake" --build "$bld" || fail "$generator: build after touching $input"
        [ "$(mtime "$orb")" != "$before" ] || fail "$generator: touching $input did not rebuild the blob"
    done

    before=$(mtime "$orb")
    echo "== $generator: no change, rebuild"
    "$cmake" --build "$bld" | tee "$work/noop-$tag.log" || fail "$generator: no-op build"
    [ "$(mtime "$orb")" = "$before" ] || fail "$generator: a build with no change rebuilt the blob"
    ! grep -q "orreryc blobs/scene.orb" "$work/noop-$tag.log" || fail "$generator: a build with no change ran orreryc"
done

rm -rf "$work"
echo "PASS: cmake package (${generators[*]})"
