# ORRERY_SANITIZE=ON builds everything under AddressSanitizer (with LeakSanitizer) and
# UndefinedBehaviorSanitizer, any report fatal (-fno-sanitize-recover=all), and makes every test
# run with the options below; tools/test builds such a tree in build-asan/ after the normal one.
#
# The runtimes are linked statically (-static-libasan, -static-libubsan: GCC links them
# dynamically by default). ASan then needs no place at the front of the library list, so
# a program started under an LD_PRELOAD (stdbuf -oL, as the viewer tests start `orrery view`)
# runs instrumented too instead of refusing to start ("ASan runtime does not come first in
# initial library list").
option(ORRERY_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

set(ORRERY_SANITIZER_TEST_ENVIRONMENT "")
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
    # A report ends the process with a failing status (23, no status of ours) and is written to
    # sanitizer-reports/ in the build tree, one file per process: many tests run orreryc, orrery
    # and generator and expect them to fail (status 1), which a report in such a child would
    # also satisfy, so tools/test fails the run when any report file exists, and prints it.
    # Leaks are checked at exit, with the suppressions (each with its reason) in
    # tests/sanitizer/lsan.supp.
    set(ORRERY_SANITIZER_REPORTS ${CMAKE_BINARY_DIR}/sanitizer-reports)
    file(MAKE_DIRECTORY ${ORRERY_SANITIZER_REPORTS})
    set(ORRERY_SANITIZER_TEST_ENVIRONMENT
        "ASAN_OPTIONS=detect_leaks=1:halt_on_error=1:exitcode=23:strict_init_order=1:log_path=${ORRERY_SANITIZER_REPORTS}/asan"
        "UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1:exitcode=23:log_path=${ORRERY_SANITIZER_REPORTS}/ubsan"
        "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/sanitizer/lsan.supp:print_suppressions=0")
endif()
