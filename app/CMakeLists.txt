# skytrace_app: the command line, the headless runner and (with the GUI) the main window, as a library
# so that tests/app can drive them; the executable is a thin main.cpp.
file(GLOB SKYTRACE_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
list(FILTER SKYTRACE_APP_SOURCES EXCLUDE REGEX "/main\\.cpp$")
# Without the GUI only the command line, the headless runner and the demo locator are built.
if(NOT TARGET skytrace_widgets OR NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/guiapp.cpp)
    list(FILTER SKYTRACE_APP_SOURCES INCLUDE REGEX "/(commandline|headlessrunner|campaignrunner|outputstage|demolocator)\\.(cpp|h)$")
endif()

add_library(skytrace_app STATIC ${SKYTRACE_APP_SOURCES})
target_include_directories(skytrace_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(skytrace_app PUBLIC skytrace_core Qt6::Gui)
if(TARGET skytrace_widgets)
    target_link_libraries(skytrace_app PUBLIC skytrace_widgets)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/guiapp.cpp)
        target_compile_definitions(skytrace_app PUBLIC SKYTRACE_WITH_GUI=1)
    endif()
endif()
# Translations (DESIGN §1 translations/): lupdate scans the document, the widgets, the app, the model and reader registries and the table models, lrelease compiles the
# .ts files at build time into :/i18n. `cmake --build build --target update_translations` refreshes
# the .ts files after strings change.
if(TARGET skytrace_widgets AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/guiapp.cpp)
    file(GLOB SKYTRACE_TS_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/translations/skytrace_*.ts)
    if(SKYTRACE_TS_FILES)
        get_target_property(_widgets_sources skytrace_widgets SOURCES)
        get_target_property(_widgets_dir skytrace_widgets SOURCE_DIR)
        set(_lupdate_sources ${SKYTRACE_APP_SOURCES})
        foreach(_source ${_widgets_sources})
            if(IS_ABSOLUTE ${_source})
                list(APPEND _lupdate_sources ${_source})
            else()
                list(APPEND _lupdate_sources ${_widgets_dir}/${_source})
            endif()
        endforeach()
        # The document library's messages (Document, Autosaver: tr()), scanned with the widgets'
        # before it was a library of its own.
        get_target_property(_document_sources skytrace_document SOURCES)
        get_target_property(_document_dir skytrace_document SOURCE_DIR)
        foreach(_source ${_document_sources})
            if(IS_ABSOLUTE ${_source})
                list(APPEND _lupdate_sources ${_source})
            else()
                list(APPEND _lupdate_sources ${_document_dir}/${_source})
            endif()
        endforeach()
        # The registries' titles and labels (QT_TRANSLATE_NOOP, contexts "MotionModel", "Readers",
        # "Estimator", "Strategy", "Figures").
        list(APPEND _lupdate_sources ${PROJECT_SOURCE_DIR}/core/tracking/modelregistry.cpp
            ${PROJECT_SOURCE_DIR}/core/export/figurenames.cpp
            ${PROJECT_SOURCE_DIR}/core/io/readerregistry.cpp ${PROJECT_SOURCE_DIR}/core/analysis/estimator.cpp
            ${PROJECT_SOURCE_DIR}/core/analysis/strategies.cpp)
        # The table models' headers and tooltips (tr() in SegmentsModel and StatisticsModel): the
        # German UI showed them in English (issue #11 item 14).
        list(APPEND _lupdate_sources ${PROJECT_SOURCE_DIR}/core/tablemodels/segmentsmodel.cpp
            ${PROJECT_SOURCE_DIR}/core/tablemodels/statisticsmodel.cpp)
        # The import dialog's data-quality lines and the clock mismatch of truth and estimates
        # (QObject::tr in io/inputquality.cpp, issue #26).
        list(APPEND _lupdate_sources ${PROJECT_SOURCE_DIR}/core/io/inputquality.cpp)
        qt_add_lupdate(skytrace_app TS_FILES ${SKYTRACE_TS_FILES} SOURCES ${_lupdate_sources}
            OPTIONS -no-obsolete -locations none)
        qt_add_lrelease(skytrace_app TS_FILES ${SKYTRACE_TS_FILES} QM_FILES_OUTPUT_VARIABLE SKYTRACE_QM_FILES)
        qt_add_resources(skytrace_app skytrace_translations PREFIX /i18n BASE ${CMAKE_CURRENT_BINARY_DIR}
            FILES ${SKYTRACE_QM_FILES})
    endif()
endif()

target_compile_definitions(skytrace_app PRIVATE
    SKYTRACE_SOURCE_DEMO_DIR="${PROJECT_SOURCE_DIR}/resources/demo")
skytrace_set_warnings(skytrace_app)

add_executable(skytrace main.cpp)
target_link_libraries(skytrace PRIVATE skytrace_app)
skytrace_set_warnings(skytrace)
install(TARGETS skytrace RUNTIME DESTINATION bin)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/resources/demo/ DESTINATION share/skytrace/demo OPTIONAL)
