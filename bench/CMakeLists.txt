# Google Benchmark targets: wall-time measurements, never run as tests.
file(GLOB FEATHERFOLD_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(featherfold_bench ${FEATHERFOLD_BENCH_SOURCES})
target_link_libraries(featherfold_bench PRIVATE featherfold benchmark::benchmark benchmark::benchmark_main featherfold_program)
set_target_properties(featherfold_bench PROPERTIES UNITY_BUILD ${FEATHERFOLD_UNITY_BUILD})
target_compile_definitions(featherfold_bench PRIVATE FEATHERFOLD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_definitions(featherfold_bench PRIVATE FEATHERFOLD_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
# The C++ side of the NumPy/SciPy peer comparison (bench/peer/compare_kmethod.py).
add_executable(featherfold_kmethod_sweep ${CMAKE_CURRENT_SOURCE_DIR}/peer/kmethod_sweep.cpp)
target_link_libraries(featherfold_kmethod_sweep PRIVATE featherfold featherfold_program)
