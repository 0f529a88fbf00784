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
# Decision: ctest runs the properties from a fixed RapidCheck seed, so a CI verdict is reproducible and
# cannot flip by the luck of a draw; fresh seeds are the job of campaigns (proofs/property_campaign.sh,
# proofs/check.sh without --quick), which print theirs. -DWSAN_RC_SEED=random gives RapidCheck's own
# random seed (and lets RC_PARAMS from the environment through).
set(WSAN_RC_SEED 20261224 CACHE STRING "RapidCheck seed for the property tests under ctest (a number, or random)")
if(WSAN_RC_SEED STREQUAL "random")
  gtest_discover_tests(wsan_properties DISCOVERY_TIMEOUT 60 PROPERTIES LABELS property)
elseif(WSAN_RC_SEED MATCHES "^[0-9]+$")
  gtest_discover_tests(wsan_properties DISCOVERY_TIMEOUT 60 PROPERTIES LABELS property ENVIRONMENT "RC_PARAMS=seed=${WSAN_RC_SEED}")
else()
  message(FATAL_ERROR "WSAN_RC_SEED must be a number or random, got '${WSAN_RC_SEED}'")
endif()
