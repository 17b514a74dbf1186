# skytrace_core: parsing, frames, alignment, tracking, analysis, simulation, project file.
# Qt6::Core, Eigen, GDAL and NLopt only — never Widgets or QCustomPlot (checked in the top-level CMakeLists).
# Sources are collected per sub-directory so that adding a class needs no edit here.
file(GLOB_RECURSE SKYTRACE_CORE_SOURCES CONFIGURE_DEPENDS
    ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)

add_library(skytrace_core STATIC ${SKYTRACE_CORE_SOURCES})
target_include_directories(skytrace_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(skytrace_core PUBLIC Qt6::Core Eigen3::Eigen GDAL::GDAL PRIVATE NLopt::nlopt)
configure_file(version.h.in ${CMAKE_CURRENT_BINARY_DIR}/skytrace_version.h @ONLY)
skytrace_set_warnings(skytrace_core)
# The filters are fixed-size Eigen templates: at -O2 (the default preset, RelWithDebInfo) gcc 12
# leaves the CA and CT steps ~40 % slower than at -O3 (callgrind instruction counts of one step:
# CA 1,730 → 1,220, CT 2,400 → 1,450). Release already uses -O3.
target_compile_options(skytrace_core PRIVATE $<$<CONFIG:RelWithDebInfo>:-O3>)
# Eigen headers are third-party: keep their warnings out of ours.
get_target_property(_eigen_inc Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
target_include_directories(skytrace_core SYSTEM PUBLIC ${_eigen_inc})
