cmake_minimum_required(VERSION 3.25)
project(Skytrace VERSION 0.2.0 LANGUAGES CXX
        DESCRIPTION "Workbench for passive-RF UAV localization experiments")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_AUTOMOC ON)
set(CMAKE_AUTORCC ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(SKYTRACE_BUILD_TESTS "Build the QtTest suites" ON)
option(SKYTRACE_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(SKYTRACE_BUILD_GUI "Build the widgets library and the GUI" ON)

find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Concurrent Widgets Svg PrintSupport Test LinguistTools)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(GDAL CONFIG REQUIRED)
# Exported figures are PNG files written by widgets/figures/pngencoder.cpp, their pixels compressed by
# libdeflate (libdeflate-dev): a third faster than zlib behind libpng at a smaller size, and the
# encoding was half of a segment-grid page's time.
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBDEFLATE REQUIRED IMPORTED_TARGET libdeflate)
# NLopt (libnlopt-dev): the bounded derivative-free optimiser of the covariance tuning
# (core/analysis/tuning.cpp, BOBYQA); a tested library instead of a hand-written Nelder–Mead.
find_package(NLopt CONFIG REQUIRED)
find_package(QCustomPlotQt6 CONFIG)

# Flags for our own code only (targets call skytrace_set_warnings). CI builds with
# SKYTRACE_WERROR=ON (.ci/run): a warning fails the build there.
option(SKYTRACE_WERROR "Treat compiler warnings in Skytrace's own code as errors" OFF)
function(skytrace_set_warnings target)
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
    if(SKYTRACE_WERROR)
        target_compile_options(${target} PRIVATE -Werror)
    endif()
    target_compile_definitions(${target} PRIVATE
        QT_NO_CAST_FROM_ASCII QT_NO_CAST_TO_ASCII QT_NO_FOREACH
        QT_DISABLE_DEPRECATED_BEFORE=0x060400 QT_NO_URL_CAST_FROM_STRING)
endfunction()

set(SKYTRACE_VERSION_STRING ${PROJECT_VERSION})

# libFuzzer harnesses (tests/fuzz): clang only, in a tree of their own (see tests/fuzz/CMakeLists.txt).
option(SKYTRACE_FUZZ "Build the libFuzzer harnesses (clang; instruments the whole tree)" OFF)
set(_skytrace_fuzz OFF)
if(SKYTRACE_FUZZ)
    if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
        set(_skytrace_fuzz ON)
        add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                            -fno-omit-frame-pointer)
        add_link_options(-fsanitize=address,undefined)
    else()
        message(STATUS "SKYTRACE_FUZZ: the fuzz harnesses need clang (${CMAKE_CXX_COMPILER_ID} found): skipped")
    endif()
endif()

add_subdirectory(core)

# DESIGN §1: the core library must never depend on widgets or QCustomPlot.
get_target_property(_core_links skytrace_core LINK_LIBRARIES)
foreach(_lib IN LISTS _core_links)
    if(_lib MATCHES "Widgets|QCustomPlot|PrintSupport")
        message(FATAL_ERROR "skytrace_core must not link ${_lib} (core has no widgets; see docs/DESIGN.md §1)")
    endif()
endforeach()

# The document library (document, undo commands, load, rerun, autosave) sits between core and the
# widgets and must not reach up either: its tests (tests/document) run without QtWidgets.
add_subdirectory(document)
get_target_property(_document_links skytrace_document LINK_LIBRARIES)
foreach(_lib IN LISTS _document_links)
    if(_lib MATCHES "Widgets|QCustomPlot|PrintSupport")
        message(FATAL_ERROR "skytrace_document must not link ${_lib} (see docs/ARCHITECTURE.md, Libraries)")
    endif()
endforeach()

if(SKYTRACE_BUILD_GUI)
    if(NOT QCustomPlotQt6_FOUND)
        message(FATAL_ERROR "QCustomPlot for Qt 6 not found: install libqcustomplot-dev (packaging/install-deps.sh)")
    endif()
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/widgets/CMakeLists.txt)
        add_subdirectory(widgets)
    endif()
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/app/CMakeLists.txt)
    add_subdirectory(app)
endif()

if(SKYTRACE_BUILD_TESTS)
    enable_testing()
    add_subdirectory(tests)
endif()

if(_skytrace_fuzz)
    add_subdirectory(tests/fuzz)
endif()

# Developer tools (simulator front end) live in tools/.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tools/CMakeLists.txt)
    add_subdirectory(tools)
endif()

# Desktop integration and the Debian package (cpack -G DEB).
install(FILES packaging/io.github.skytrace.Skytrace.desktop DESTINATION share/applications)
install(FILES packaging/io.github.skytrace.Skytrace.metainfo.xml DESTINATION share/metainfo)
set(CPACK_PACKAGE_NAME skytrace)
set(CPACK_PACKAGE_VENDOR "The Skytrace developers")
set(CPACK_PACKAGE_CONTACT "The Skytrace developers <dev@skytrace.invalid>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
include(CPack)
