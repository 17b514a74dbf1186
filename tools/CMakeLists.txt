# Developer tools built on skytrace_core.

# skytrace-sim: writes simulated experiments (the committed demo in resources/demo/ comes from it).
add_executable(skytrace-sim skytrace-sim.cpp)
target_link_libraries(skytrace-sim PRIVATE skytrace_core)
skytrace_set_warnings(skytrace-sim)
