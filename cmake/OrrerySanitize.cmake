# ORRERY_SANITIZE=ON builds everything under AddressSanitizer (with LeakSanitizer) and
# UndefinedBehaviorSanitizer, any report fatal (-fno-sanitize-recover=all); tools/test builds
# such a tree in build-asan/ after the normal one and runs the suite there with the sanitizers'
# options (report files, suppressions) in the environment.
#
# The runtimes are linked statically (-static-libasan, -static-libubsan: GCC links them
# dynamically by default). ASan then needs no place at the front of the library list, so
# a program started under an LD_PRELOAD (stdbuf -oL, as the viewer tests start `orrery view`)
# runs instrumented too instead of refusing to start ("ASan runtime does not come first in
# initial library list").
option(ORRERY_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

if(ORRERY_SANITIZE)
    set(_flags -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
    add_compile_options(${_flags})
    add_link_options(${_flags})
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
        add_link_options(-static-libasan -static-libubsan)
        # GCC 12's -Wmaybe-uninitialized sees the sanitizers' instrumentation, not our code
        # (inside <regex>'s std::function, for one: an error with -Werror). The normal build
        # keeps the warning, as an error.
        add_compile_options(-Wno-maybe-uninitialized)
    endif()
endif()
