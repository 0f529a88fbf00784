# The echo-wave example, built either inside wsan's tree or on its own against an installed wsan:
#   cmake -S examples/echo -B build-echo -DCMAKE_PREFIX_PATH=<wsan prefix> && cmake --build build-echo
cmake_minimum_required(VERSION 3.21)
project(wsan_echo_example LANGUAGES CXX)
if(NOT TARGET wsan::wsan)
  find_package(wsan 0.2 REQUIRED)
endif()
find_package(CLI11 REQUIRED CONFIG)  # explore_main's command line
add_executable(echo_explore main.cpp)
target_link_libraries(echo_explore PRIVATE wsan::wsan CLI11::CLI11)
target_include_directories(echo_explore PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
