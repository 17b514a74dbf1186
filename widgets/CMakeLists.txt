# skytrace_widgets: QCustomPlot views, panels, plot builders, dialogs and figure export, on top of
# skytrace_document (which brings core); the document itself is in ../document.
# Every widgets/**/*.cpp is compiled, so adding a class needs no edit here.
file(GLOB_RECURSE SKYTRACE_WIDGETS_SOURCES CONFIGURE_DEPENDS
    ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)

set(_widget_cpp ${SKYTRACE_WIDGETS_SOURCES})
list(FILTER _widget_cpp INCLUDE REGEX "\\.cpp$")
if(NOT _widget_cpp)
    return()
endif()

add_library(skytrace_widgets STATIC ${SKYTRACE_WIDGETS_SOURCES})
target_include_directories(skytrace_widgets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(skytrace_widgets PUBLIC skytrace_document skytrace_core Qt6::Widgets Qt6::Svg Qt6::PrintSupport
    QCustomPlotQt6::QCustomPlotQt6 PkgConfig::LIBDEFLATE)
target_compile_definitions(skytrace_widgets PUBLIC QCUSTOMPLOT_USE_LIBRARY)
skytrace_set_warnings(skytrace_widgets)
