# One Google Benchmark program per bench_*.cpp. Not run by ctest (timings do not belong in tests);
# `make bench` runs them all.
file(GLOB _benches CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(_src IN LISTS _benches)
    get_filename_component(_name ${_src} NAME_WE)
    add_executable(${_name} ${_src})
    target_link_libraries(${_name} PRIVATE skytrace_core benchmark::benchmark)
    if(TARGET skytrace_widgets AND _name MATCHES "gui")
        target_link_libraries(${_name} PRIVATE skytrace_widgets)
    endif()
    if(TARGET skytrace_app AND _name MATCHES "headless")
        target_link_libraries(${_name} PRIVATE skytrace_app) # the headless runner and the figures
    endif()
    target_compile_definitions(${_name} PRIVATE SKYTRACE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    skytrace_set_warnings(${_name})
    # Benchmarks instantiate the filter templates themselves: same optimisation as the core library.
    target_compile_options(${_name} PRIVATE $<$<CONFIG:RelWithDebInfo>:-O3>)
endforeach()
