find_package(CLI11 REQUIRED CONFIG)
add_executable(wsan_cli wsan.cpp cmd_explore.cpp cmd_prove.cpp cmd_promela.cpp cmd_navigate.cpp cmd_elect.cpp cmd_tour.cpp cmd_allocate.cpp cmd_holes.cpp)
set_target_properties(wsan_cli PROPERTIES OUTPUT_NAME wsan RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_link_libraries(wsan_cli PRIVATE wsan::wsan wsan_baselines wsan_baselines_ompl CLI11::CLI11 wsan_project_options)
