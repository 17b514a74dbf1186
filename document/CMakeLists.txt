# skytrace_document: the open experiment the GUI edits — Document (project, latest run, undo stack),
# the undo commands, the linked selection, the background load (LoadTask), the rerun worker and the
# autosaver. Qt6 Core/Gui (QUndoStack is in QtGui) and Concurrent on top of core — never Widgets,
# QCustomPlot or PrintSupport (checked in the top-level CMakeLists), so that tests/document links no
# widgets. Every document/*.cpp is compiled, so adding a command needs no edit here.
file(GLOB_RECURSE SKYTRACE_DOCUMENT_SOURCES CONFIGURE_DEPENDS
    ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)

add_library(skytrace_document STATIC ${SKYTRACE_DOCUMENT_SOURCES})
# The include root is the repository root, not this folder: the headers are included as
# "document/document.h" (as they were under widgets/, whose include root was widgets/), so every
# existing include keeps working and the prefix says which library a header is from. Exporting the
# parent folder makes "core/…" or "widgets/…" spellable too, but nothing of widgets compiles here
# (no QtWidgets include path), and a nested document/document/ folder or a generated include tree
# would be the only alternatives.
target_include_directories(skytrace_document PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(skytrace_document PUBLIC skytrace_core Qt6::Core Qt6::Gui Qt6::Concurrent)
skytrace_set_warnings(skytrace_document)
