# orrery_common: what the compiler and the runtime may both use, below both of them:
# result.h (the one error convention, header-only), huge_pages (one madvise, for the large
# arrays a benchmark shows it pays for) and html_text (escaping text for HTML pages). It
# depends on the standard library only and includes neither stage's code.
add_library(orrery_common STATIC huge_pages.cpp html_text.cpp)
target_include_directories(orrery_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(orrery_common PRIVATE orrery_warnings)
