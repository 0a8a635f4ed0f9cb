# The page `orrery export scene.html` writes carries a script: web/src/main.js and its imports
# (three.js from web/node_modules, installed by `npm ci` in web/, which tools/setup runs),
# bundled by esbuild at build time into one minified IIFE, then built into the `orrery` program
# with web/src/page.css as a generated .cpp (orrery_web_bundle, runtime/export/web_bundle.h).
# With ORRERY_WEB=OFF the program is built without it and refuses to write a page.
option(ORRERY_WEB "Build the web page export into orrery (needs `npm ci` in web/)" ON)

if(NOT ORRERY_WEB)
    add_library(orrery_web_bundle STATIC ${PROJECT_SOURCE_DIR}/runtime/export/web_bundle_absent.cpp)
    target_include_directories(orrery_web_bundle PUBLIC ${PROJECT_SOURCE_DIR}/runtime)
    target_link_libraries(orrery_web_bundle PRIVATE orrery_warnings)
    return()
endif()

set(ORRERY_WEB_DIR ${PROJECT_SOURCE_DIR}/web)
set(ORRERY_ESBUILD ${ORRERY_WEB_DIR}/node_modules/.bin/esbuild)
if(NOT EXISTS ${ORRERY_ESBUILD})
    message(FATAL_ERROR "esbuild is not installed in web/node_modules: run tools/setup (which "
                        "runs `npm ci` in web/), or configure with -DORRERY_WEB=OFF to build "
                        "orrery without the web page export")
endif()

file(GLOB_RECURSE ORRERY_WEB_SOURCES CONFIGURE_DEPENDS ${ORRERY_WEB_DIR}/src/*.js)
set(ORRERY_WEB_STYLE ${ORRERY_WEB_DIR}/src/page.css)
set(ORRERY_WEB_SCRIPT ${CMAKE_BINARY_DIR}/web/orrery-page.js)
set(ORRERY_WEB_DATA ${CMAKE_BINARY_DIR}/web/web_bundle_data.cpp)

# --charset=ascii: the page's bytes need no encoding guess; esbuild also escapes "</script" so
# that the bundle can sit inside a <script> element. The licence comments are kept.
add_custom_command(OUTPUT ${ORRERY_WEB_SCRIPT}
    COMMAND ${ORRERY_ESBUILD} ${ORRERY_WEB_DIR}/src/main.js --bundle --minify --format=iife
            --target=es2020 --charset=ascii --log-level=warning --outfile=${ORRERY_WEB_SCRIPT}
    DEPENDS ${ORRERY_WEB_SOURCES} ${ORRERY_WEB_DIR}/package-lock.json
    WORKING_DIRECTORY ${ORRERY_WEB_DIR}
    COMMENT "Bundling the web page's script (esbuild)"
    VERBATIM)
add_custom_command(OUTPUT ${ORRERY_WEB_DATA}
    COMMAND ${CMAKE_COMMAND} -DSCRIPT=${ORRERY_WEB_SCRIPT} -DSTYLE=${ORRERY_WEB_STYLE}
            -DOUTPUT=${ORRERY_WEB_DATA} -P ${PROJECT_SOURCE_DIR}/cmake/OrreryEmbedWeb.cmake
    DEPENDS ${ORRERY_WEB_SCRIPT} ${ORRERY_WEB_STYLE} ${PROJECT_SOURCE_DIR}/cmake/OrreryEmbedWeb.cmake
    COMMENT "Embedding the web page's script and style"
    VERBATIM)
add_library(orrery_web_bundle STATIC ${ORRERY_WEB_DATA})
target_include_directories(orrery_web_bundle PUBLIC ${PROJECT_SOURCE_DIR}/runtime)
target_link_libraries(orrery_web_bundle PRIVATE orrery_warnings)
