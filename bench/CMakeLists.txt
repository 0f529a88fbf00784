find_package(benchmark REQUIRED)
add_executable(wsan_bench bench_main.cpp)
set_target_properties(wsan_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_link_libraries(wsan_bench PRIVATE wsan::wsan wsan::tbb benchmark::benchmark wsan_project_options)
