find_package(CLI11 REQUIRED CONFIG)
add_executable(wsan_cli wsan.cpp cli_common.cpp cmd_deploy.cpp cmd_levels.cpp cmd_explore.cpp cmd_prove.cpp cmd_promela.cpp cmd_navigate.cpp cmd_elect.cpp cmd_tour.cpp cmd_allocate.cpp cmd_holes.cpp cmd_report.cpp cmd_render.cpp cmd_hw.cpp
               # the report's figures, one file each (apps/report/report.hpp: the registry they add themselves to)
               report/fig7_1.cpp report/fig7_2.cpp report/fig7_3.cpp report/fig7_4.cpp report/fig7_5.cpp report/fig7_6.cpp report/fig7_7.cpp
               report/fig7_8.cpp report/fig7_9.cpp report/fig7_10_11.cpp report/noise.cpp report/obstacles.cpp report/faults.cpp report/proofs.cpp)
set_target_properties(wsan_cli PROPERTIES OUTPUT_NAME wsan RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_link_libraries(wsan_cli PRIVATE wsan::wsan wsan_baselines wsan_baselines_ompl wsan_hw wsan::nauty wsan::tbb CLI11::CLI11 wsan_project_options)
target_compile_definitions(wsan_cli PRIVATE WSAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
find_package(Threads REQUIRED)
target_link_libraries(wsan_cli PRIVATE Threads::Threads)
