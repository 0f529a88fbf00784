cmake_minimum_required(VERSION 3.21)
project(wsan VERSION 0.2.0 DESCRIPTION "UGV navigation and coverage-hole patching in coordinate-free WSANs" LANGUAGES CXX)

# One header-only INTERFACE target over lib/; everything else is gated by options.
option(WSAN_BUILD_TESTS "Build unit tests, properties and consumer checks" ${PROJECT_IS_TOP_LEVEL})
option(WSAN_BUILD_APPS "Build the wsan command-line tool" ${PROJECT_IS_TOP_LEVEL})
option(WSAN_BUILD_BENCH "Build the Google Benchmark suite" ${PROJECT_IS_TOP_LEVEL})
option(WSAN_WERROR "Treat warnings as errors in wsan's own targets" OFF)
option(WSAN_SANITIZE "Build wsan's own targets with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(WSAN_TSAN "Build wsan_thread_tests (the code that uses threads) with ThreadSanitizer" OFF)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(nlohmann_json 3.2 REQUIRED)

add_library(wsan INTERFACE)
add_library(wsan::wsan ALIAS wsan)
target_include_directories(wsan INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/lib> $<INSTALL_INTERFACE:include>)
target_link_libraries(wsan INTERFACE Eigen3::Eigen Boost::headers nlohmann_json::nlohmann_json)
target_compile_features(wsan INTERFACE cxx_std_20)

# --- install + find_package(wsan) ---
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(DIRECTORY lib/wsan DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS wsan EXPORT wsanTargets)
install(EXPORT wsanTargets NAMESPACE wsan:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/wsan)
configure_package_config_file(cmake/wsanConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/wsanConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/wsan)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/wsanConfigVersion.cmake COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/wsanConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/wsanConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/wsan)

if(NOT PROJECT_IS_TOP_LEVEL)
  return()
endif()

# --- the comparison baselines (header-only, baselines/include; not installed with the library) ---
add_library(wsan_baselines INTERFACE)
target_include_directories(wsan_baselines INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/baselines/include)
target_link_libraries(wsan_baselines INTERFACE wsan)

# --- nauty, for the explorer's symmetry by canonical labelling (wsan/run/nauty_labeller.hpp; opt-in) ---
find_package(PkgConfig REQUIRED)
pkg_check_modules(NAUTY REQUIRED IMPORTED_TARGET nauty)
add_library(wsan_nauty INTERFACE)
add_library(wsan::nauty ALIAS wsan_nauty)
target_link_libraries(wsan_nauty INTERFACE wsan PkgConfig::NAUTY)

# --- oneTBB, for the explorer's parallel breadth-first search (wsan/run/tbb_executor.hpp; opt-in) ---
find_package(TBB REQUIRED)
add_library(wsan_tbb INTERFACE)
add_library(wsan::tbb ALIAS wsan_tbb)
target_link_libraries(wsan_tbb INTERFACE wsan TBB::tbb)

# --- the hardware adapter (header-only protocols, hw_adapter/include) ---
add_library(wsan_hw INTERFACE)
target_include_directories(wsan_hw INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/hw_adapter/include)
target_compile_features(wsan_hw INTERFACE cxx_std_20)

# --- wsan's own targets: warnings, sanitizers ---
add_library(wsan_project_options INTERFACE)
target_compile_options(wsan_project_options INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
if(WSAN_WERROR)
  target_compile_options(wsan_project_options INTERFACE -Werror)
endif()
if(WSAN_TSAN)
  target_compile_options(wsan_project_options INTERFACE -fsanitize=thread -fno-omit-frame-pointer)
  target_link_options(wsan_project_options INTERFACE -fsanitize=thread)
endif()
if(WSAN_SANITIZE)
  target_compile_options(wsan_project_options INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(wsan_project_options INTERFACE -fsanitize=address,undefined)
endif()
# The library alone (configure with WSAN_BUILD_TESTS, _APPS and _BENCH OFF and without WSAN_FUZZ, then
# cmake --install) needs none of the rest, OMPL included.
if(NOT (WSAN_BUILD_APPS OR WSAN_BUILD_TESTS OR WSAN_BUILD_BENCH OR WSAN_FUZZ))
  return()
endif()
# --- the OMPL optimal-path baseline: OMPL in one translation unit (baselines/src/ompl_path.cpp) ---
find_package(ompl REQUIRED)  # lower case; no imported target is shipped
add_library(wsan_ompl_imported INTERFACE IMPORTED)
target_include_directories(wsan_ompl_imported SYSTEM INTERFACE ${OMPL_INCLUDE_DIRS})
target_link_libraries(wsan_ompl_imported INTERFACE ${OMPL_LIBRARIES})
add_library(wsan_baselines_ompl STATIC baselines/src/ompl_path.cpp)
target_link_libraries(wsan_baselines_ompl PUBLIC wsan_baselines PRIVATE wsan_ompl_imported wsan_project_options)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

if(WSAN_BUILD_APPS)
  add_subdirectory(apps)
endif()
if(WSAN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(examples/echo)
  add_subdirectory(tests)
  add_subdirectory(properties)
endif()
if(WSAN_BUILD_BENCH)
  add_subdirectory(bench)
endif()
option(WSAN_FUZZ "Build the libFuzzer targets (clang; tests/fuzz/run.sh)" OFF)
if(WSAN_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
