find_package(GTest REQUIRED)
find_package(rapidcheck REQUIRED)
# NLopt's C++ build (two config files share the name NLopt; pin the nlopt_cxx one, see dependencies.md).
find_package(NLopt CONFIG REQUIRED PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/nlopt_cxx NO_DEFAULT_PATH)
include(GoogleTest)

# All RapidCheck properties in one executable (RapidCheck + gtest is a heavy translation unit).
add_executable(wsan_properties
  level_assignment/algorithm2_equals_algorithm1.cpp
  level_assignment/broadcast_bounds.cpp
  level_assignment/mutants.cpp
  navigation/lemma_4_1.cpp
  navigation/monotone_descent.cpp
  election/unique_leader.cpp)
target_include_directories(wsan_properties PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(wsan_properties PRIVATE wsan::wsan rapidcheck rapidcheck_gtest GTest::gtest_main NLopt::nlopt_cxx wsan_project_options)
gtest_discover_tests(wsan_properties DISCOVERY_TIMEOUT 60 PROPERTIES LABELS property)
