# libFuzzer harnesses (issue #14), built only with SKYTRACE_FUZZ=ON and clang (the top-level
# CMakeLists checks both). Configure a separate tree, e.g. `make fuzz` or:
#   CC=clang-14 CXX=clang++-14 cmake -S . -B build-fuzz -G Ninja -DSKYTRACE_FUZZ=ON \
#     -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSKYTRACE_BUILD_GUI=OFF -DSKYTRACE_BUILD_TESTS=OFF \
#     -DSKYTRACE_BUILD_BENCHMARKS=OFF
# SKYTRACE_FUZZ adds -fsanitize=fuzzer-no-link,address,undefined to every target of the tree (core
# included, so its edges are instrumented); the harnesses alone link with -fsanitize=fuzzer.
# tests/fuzz/run.sh SECONDS runs each harness over a copy of its committed seed corpus.

# The harnesses need the readers, the time parser and the project file only: they link a library of
# those core folders (and the motion-model registry the project file reads), built here with the fuzz instrumentation (the analysis code is not needed,
# and clang 14 cannot compile all of it: C++20 lambdas capturing structured bindings).
file(GLOB_RECURSE _fuzz_core_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/core/*.cpp)
list(FILTER _fuzz_core_sources INCLUDE REGEX
    "/core/((data|io|project|util)/|export/atomicwrite|geo/localframe|tracking/(filtersettings|noisedefaults|modelregistry|chisquare))")
add_library(skytrace_fuzz_core STATIC ${_fuzz_core_sources})
target_include_directories(skytrace_fuzz_core PUBLIC ${PROJECT_SOURCE_DIR}/core ${PROJECT_BINARY_DIR}/core)
get_target_property(_eigen_inc Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
target_include_directories(skytrace_fuzz_core SYSTEM PUBLIC ${_eigen_inc})
target_link_libraries(skytrace_fuzz_core PUBLIC Qt6::Core Eigen3::Eigen GDAL::GDAL)
skytrace_set_warnings(skytrace_fuzz_core)

set(SKYTRACE_FUZZERS csv_tokenizer track_reader sensor_reader time_parser project_roundtrip kml_reader
    ulog_parser dataflash_parser tlog_parser)
foreach(_name IN LISTS SKYTRACE_FUZZERS)
    add_executable(fuzz_${_name} fuzz_${_name}.cpp)
    target_link_libraries(fuzz_${_name} PRIVATE skytrace_fuzz_core)
    target_link_options(fuzz_${_name} PRIVATE -fsanitize=fuzzer)
    skytrace_set_warnings(fuzz_${_name})
endforeach()

list(TRANSFORM SKYTRACE_FUZZERS PREPEND fuzz_)
add_custom_target(fuzzers)
add_dependencies(fuzzers ${SKYTRACE_FUZZERS})
