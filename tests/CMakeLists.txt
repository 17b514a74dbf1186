# One QtTest executable per tst_*.cpp file; the file name (without tst_) is the test name.
# Core tests link only skytrace_core, document tests skytrace_document (no widgets); widget/app tests
# also link the widgets library.

set(SKYTRACE_TEST_DATA_DIR ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(SKYTRACE_SOURCE_DIR ${PROJECT_SOURCE_DIR})

# Per test: 300 s; under sanitizers (the debug preset, -O0 + ASan/UBSan) tst_ekf's stress test alone
# takes ~280 s on this 2-core machine, so those builds get 1200 s.
if(CMAKE_CXX_FLAGS MATCHES "sanitize")
    set(SKYTRACE_TEST_TIMEOUT 1200)
else()
    set(SKYTRACE_TEST_TIMEOUT 300)
endif()

function(skytrace_add_tests dir)
    cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
    file(GLOB _tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/tst_*.cpp)
    foreach(_src IN LISTS _tests)
        get_filename_component(_name ${_src} NAME_WE)
        set(_target ${dir}_${_name})
        add_executable(${_target} ${_src})
        target_link_libraries(${_target} PRIVATE ${ARG_LIBS} Qt6::Test)
        target_include_directories(${_target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/common)
        target_compile_definitions(${_target} PRIVATE
            SKYTRACE_TEST_DATA_DIR="${SKYTRACE_TEST_DATA_DIR}"
            SKYTRACE_SOURCE_DIR="${SKYTRACE_SOURCE_DIR}"
            SKYTRACE_BINARY_DIR="${PROJECT_BINARY_DIR}")
        skytrace_set_warnings(${_target})
        add_test(NAME ${_target} COMMAND ${_target})
        set_tests_properties(${_target} PROPERTIES
            ENVIRONMENT "QT_QPA_PLATFORM=offscreen;LC_ALL=C.UTF-8" TIMEOUT ${SKYTRACE_TEST_TIMEOUT})
    endforeach()
endfunction()

skytrace_add_tests(core LIBS skytrace_core)
# The document library's tests link no widgets (the proof that it needs none).
skytrace_add_tests(document LIBS skytrace_document)
if(TARGET skytrace_widgets)
    skytrace_add_tests(widgets LIBS skytrace_widgets)
endif()
if(TARGET skytrace_app)
    # The base class of the main-window tests (a QObject, so moc'ed once here rather than per test).
    add_library(skytrace_mainwindowtest STATIC common/mainwindowtest.cpp common/mainwindowtest.h)
    target_link_libraries(skytrace_mainwindowtest PUBLIC skytrace_app Qt6::Test)
    target_include_directories(skytrace_mainwindowtest PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/common)
    target_compile_definitions(skytrace_mainwindowtest PRIVATE SKYTRACE_SOURCE_DIR="${SKYTRACE_SOURCE_DIR}")
    skytrace_set_warnings(skytrace_mainwindowtest)
    skytrace_add_tests(app LIBS skytrace_app skytrace_mainwindowtest)
    # Hostile input against the built skytrace binary; core only for GDAL (forged GeoPackages).
    skytrace_add_tests(hostile LIBS skytrace_core)
endif()

if(SKYTRACE_BUILD_BENCHMARKS)
    find_package(benchmark CONFIG)
    if(benchmark_FOUND)
        add_subdirectory(bench)
    else()
        message(STATUS "Google Benchmark not found: benchmarks not built")
    endif()
endif()

# Packaging metadata must validate (the tools come with install-deps).
find_program(DESKTOP_FILE_VALIDATE desktop-file-validate)
find_program(APPSTREAMCLI appstreamcli)
if(DESKTOP_FILE_VALIDATE)
    add_test(NAME packaging_desktop_file
             COMMAND ${DESKTOP_FILE_VALIDATE} ${PROJECT_SOURCE_DIR}/packaging/io.github.skytrace.Skytrace.desktop)
endif()
if(APPSTREAMCLI)
    add_test(NAME packaging_metainfo
             COMMAND ${APPSTREAMCLI} validate --no-net ${PROJECT_SOURCE_DIR}/packaging/io.github.skytrace.Skytrace.metainfo.xml)
endif()

# Every document and design section the sources cite exists in the repository (issue #12).
find_package(Python3 COMPONENTS Interpreter)
if(Python3_FOUND)
    add_test(NAME docs_references COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/tools/check_doc_references.py
        ${PROJECT_SOURCE_DIR})
    add_test(NAME docs_references_selftest COMMAND Python3::Interpreter
        ${PROJECT_SOURCE_DIR}/tools/check_doc_references.py --self-test)
    # The folders of core/ include each other in one direction (no cycle).
    add_test(NAME core_folder_cycles COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/tools/check_folder_cycles.py
        ${PROJECT_SOURCE_DIR})
    add_test(NAME core_folder_cycles_selftest COMMAND Python3::Interpreter
        ${PROJECT_SOURCE_DIR}/tools/check_folder_cycles.py --self-test)
    # One namespace scheme (docs/ARCHITECTURE.md, "Names").
    add_test(NAME namespaces COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/tools/check_namespaces.py
        ${PROJECT_SOURCE_DIR})
    add_test(NAME namespaces_selftest COMMAND Python3::Interpreter
        ${PROJECT_SOURCE_DIR}/tools/check_namespaces.py --self-test)
endif()
