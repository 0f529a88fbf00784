find_package(GTest REQUIRED)
include(GoogleTest)

# One executable for all unit tests (one file per header): few heavy translation units on 2 cores.
add_executable(wsan_unit_tests
  test_topology.cpp test_deployment.cpp test_scenario.cpp test_drivers.cpp test_event_sim_reference.cpp test_level_assignment.cpp test_boost_graph.cpp
  test_explorer.cpp test_explorer_soundness.cpp test_explorer_parallel.cpp test_explorer_threads.cpp test_explorer_random.cpp test_explore_main.cpp test_levels_counterexample.cpp test_potential_field.cpp test_ugv_control.cpp test_ugv_protocol.cpp test_leader_election.cpp test_hop_maps.cpp test_touring.cpp test_task_allocation.cpp test_greedy_allocation.cpp
  test_allocation_mission.cpp test_genetic_allocator.cpp test_holes.cpp test_decentralized_holes.cpp test_patching.cpp test_holes_gudhi.cpp test_hw_protocols.cpp test_one_beacon.cpp test_obstacles.cpp test_experiment.cpp test_hw_loop.cpp test_input_limits.cpp)
list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
find_package(GLPK REQUIRED)  # exact/glpk_allocation.hpp (the ILP of Eq. 3.5–3.7)
find_package(GUDHI REQUIRED)  # test_holes_gudhi.cpp: the cross-check of the Rips homology
target_link_libraries(wsan_unit_tests PRIVATE wsan::wsan wsan_baselines wsan_baselines_ompl wsan_hw wsan::nauty wsan::tbb GTest::gtest_main GLPK::GLPK GUDHI::GUDHI wsan_project_options)
target_include_directories(wsan_unit_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR})
target_compile_definitions(wsan_unit_tests PRIVATE WSAN_CMAKE_VERSION="${PROJECT_VERSION}")
gtest_discover_tests(wsan_unit_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

# ThreadSanitizer (.ci/run): the experiment runner, the hardware loop and the explorer's parallel searches
# (on std::thread: TSan cannot see through oneTBB), the code that runs threads.
if(WSAN_TSAN)
  add_executable(wsan_thread_tests test_experiment.cpp test_hw_loop.cpp test_explorer_threads.cpp)
  target_link_libraries(wsan_thread_tests PRIVATE wsan::wsan wsan_hw GTest::gtest_main wsan_project_options)
endif()

# Docs: every relative link resolves (and the check fails on a fixture with broken ones); the README's
# command-line quick start runs line by line.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME doc_links COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/doc_links.py ${PROJECT_SOURCE_DIR})
add_test(NAME doc_links_catches_broken COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/doc_links.py ${CMAKE_CURRENT_SOURCE_DIR}/data/doc_links_broken)
set_tests_properties(doc_links_catches_broken PROPERTIES WILL_FAIL TRUE)
set_tests_properties(doc_links doc_links_catches_broken PROPERTIES LABELS docs)
# lib/wsan's include graph: acyclic and one-directional (docs/layout.md); --self-test shows it can fail.
add_test(NAME include_layers COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/include_layers.py ${PROJECT_SOURCE_DIR}/lib)
add_test(NAME include_layers_self_test COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/include_layers.py ${PROJECT_SOURCE_DIR}/lib --self-test)
set_tests_properties(include_layers include_layers_self_test PROPERTIES LABELS docs)
# docs/test-map.md: which tests exercise each header; fails when stale or when a header has no test.
# the benchmark tables in README.md and docs/performance.md are the saved summary's, generated (issue #24)
add_test(NAME bench_summary_table COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/bench/summary_table.py ${PROJECT_SOURCE_DIR}/bench/last_summary.txt
         --check ${PROJECT_SOURCE_DIR}/README.md ${PROJECT_SOURCE_DIR}/docs/performance.md)
add_test(NAME bench_summary_table_catches_stale COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/bench/summary_table.py ${PROJECT_SOURCE_DIR}/bench/last_summary.txt
         --check ${CMAKE_CURRENT_SOURCE_DIR}/data/bench_summary_stale.md)
set_tests_properties(bench_summary_table_catches_stale PROPERTIES PASS_REGULAR_EXPRESSION "1 file\\(s\\) quote numbers the summary does not print")
set_tests_properties(bench_summary_table bench_summary_table_catches_stale PROPERTIES LABELS docs)
add_test(NAME test_map COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_map.py ${PROJECT_SOURCE_DIR} --check)
set_tests_properties(test_map PROPERTIES LABELS docs)
if(TARGET wsan_cli)
  add_test(NAME readme_cli COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/readme_cli.py ${PROJECT_SOURCE_DIR}/README.md $<TARGET_FILE:wsan_cli>
           ${CMAKE_CURRENT_BINARY_DIR}/readme_cli_work)
  set_tests_properties(readme_cli PROPERTIES LABELS "docs;readme")
  # docs/cli-reference.md is generated from --help; this fails (with a diff) when it is stale.
  add_test(NAME cli_reference COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli_reference.py $<TARGET_FILE:wsan_cli>
           ${PROJECT_SOURCE_DIR}/docs/cli-reference.md --check)
  set_tests_properties(cli_reference PROPERTIES LABELS docs)
endif()

if(TARGET wsan_cli)
  add_test(NAME cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:wsan_cli> ${CMAKE_CURRENT_BINARY_DIR}/cli_work)
  set_tests_properties(cli PROPERTIES LABELS cli)
  # proofs/run_levels_targets.sh (every target set of a size, sharded per k) at N = 5 against unsharded runs.
  add_test(NAME campaign_targets COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/campaign_test.sh $<TARGET_FILE:wsan_cli> ${CMAKE_CURRENT_BINARY_DIR}/campaign_work)
  set_tests_properties(campaign_targets PROPERTIES LABELS "cli;proofs")
endif()

if(TARGET wsan_cli)
  # wsan view in a real browser (headless Chromium, installed by scripts/install-deps.sh).
  add_test(NAME browser COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/browser_test.sh $<TARGET_FILE:wsan_cli> ${CMAKE_CURRENT_BINARY_DIR}/browser_work)
  set_tests_properties(browser PROPERTIES LABELS browser)
endif()

if(TARGET wsan_cli)
  # The hardware stack end to end against its emulators (TCP and pseudo-terminals), SIGINT included.
  add_test(NAME hw_emulated COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/hw_test.sh $<TARGET_FILE:wsan_cli> ${CMAKE_CURRENT_BINARY_DIR}/hw_work)
  set_tests_properties(hw_emulated PROPERTIES LABELS hw)
endif()

if(TARGET wsan_cli)
  # The Slurm job-array recipe (docs/cluster.md) on a one-node Slurm the test starts; skipped (77) with the
  # reason where Slurm cannot start, a failure then under WSAN_REQUIRE_SLURM=1 (CI).
  add_test(NAME slurm COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm_test.sh $<TARGET_FILE:wsan_cli> ${CMAKE_CURRENT_BINARY_DIR}/slurm_work)
  set_tests_properties(slurm PROPERTIES LABELS cli SKIP_RETURN_CODE 77 TIMEOUT 900)
endif()

# The fresh-seed property campaign (proofs/property_campaign.sh): passes on real properties, reports a failure.
add_test(NAME property_campaign COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/property_campaign_test.sh ${PROJECT_BINARY_DIR})
set_tests_properties(property_campaign PROPERTIES LABELS "proofs;property")

# The claim dossier's quick subset (proofs/check.sh): bounded proofs, SMT certificates, property runs.
add_test(NAME proofs_quick COMMAND ${PROJECT_SOURCE_DIR}/proofs/check.sh --quick)
set_tests_properties(proofs_quick PROPERTIES LABELS proofs ENVIRONMENT "WSAN_BUILD_DIR=${PROJECT_BINARY_DIR}")

# Consumer projects: the library must work both through add_subdirectory and through find_package after install.
add_test(NAME consumer_add_subdirectory
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run.sh subdirectory ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/consumer_subdir ${CMAKE_CXX_COMPILER})
add_test(NAME consumer_find_package
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run.sh find_package ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/consumer_pkg ${CMAKE_CXX_COMPILER} ${PROJECT_BINARY_DIR})
set_tests_properties(consumer_add_subdirectory consumer_find_package PROPERTIES LABELS consumer RUN_SERIAL TRUE)

# The README's quick start and docs/library.md's tour, compiled and run: tests/readme_snippets.py writes
# every ```cpp block that starts with "// file: NAME.cpp" at configure time (the pages are configure
# dependencies, so an edit re-extracts).
find_package(CLI11 REQUIRED CONFIG)
set(wsan_compiled_docs ${PROJECT_SOURCE_DIR}/README.md ${PROJECT_SOURCE_DIR}/docs/library.md ${PROJECT_SOURCE_DIR}/docs/levels.md
    ${PROJECT_SOURCE_DIR}/docs/navigation.md ${PROJECT_SOURCE_DIR}/docs/multi.md ${PROJECT_SOURCE_DIR}/docs/holes.md ${PROJECT_SOURCE_DIR}/docs/explorer.md)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${wsan_compiled_docs})
execute_process(COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/readme_snippets.py ${wsan_compiled_docs} ${CMAKE_CURRENT_BINARY_DIR}/readme
                OUTPUT_VARIABLE readme_snippets RESULT_VARIABLE readme_rc ERROR_VARIABLE readme_err)
if(NOT readme_rc EQUAL 0)
  message(FATAL_ERROR "README code blocks: ${readme_err}")
endif()
foreach(snippet IN LISTS readme_snippets)
  get_filename_component(stem ${snippet} NAME_WE)
  add_executable(${stem} ${CMAKE_CURRENT_BINARY_DIR}/readme/${snippet})
  target_link_libraries(${stem} PRIVATE wsan::wsan CLI11::CLI11 wsan_project_options)
  add_test(NAME readme_${stem} COMMAND ${stem})
  set_tests_properties(readme_${stem} PROPERTIES LABELS readme)
endforeach()
set_tests_properties(readme_readme_quickstart PROPERTIES PASS_REGULAR_EXPRESSION "correct: holds after [0-9]+ states.*buggy: violated")
set_tests_properties(readme_library_tour PROPERTIES PASS_REGULAR_EXPRESSION "reached=1 ")
set_tests_properties(readme_guide_levels PROPERTIES PASS_REGULAR_EXPRESSION "rounds_messages=300 ")
set_tests_properties(readme_guide_navigation PROPERTIES PASS_REGULAR_EXPRESSION "reached=1 ")
set_tests_properties(readme_guide_multi PROPERTIES PASS_REGULAR_EXPRESSION "greedy: complete=1 .*simple: complete=1 ")
set_tests_properties(readme_guide_holes PROPERTIES PASS_REGULAR_EXPRESSION "complete=1 .*holes_after=0 ")
set_tests_properties(readme_guide_explorer PROPERTIES PASS_REGULAR_EXPRESSION "verdict=holds ")

# examples/echo: the echo wave through explore_main, with its buggy twin (tests/echo_test.sh).
add_test(NAME example_echo COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/echo_test.sh $<TARGET_FILE:echo_explore> ${CMAKE_CURRENT_BINARY_DIR}/echo_work)
set_tests_properties(example_echo PROPERTIES LABELS example)
# ... and built on its own against the installed library, as a user's project would be.
add_test(NAME example_echo_find_package
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/consumer/echo.sh ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/echo_pkg ${CMAKE_CXX_COMPILER} ${PROJECT_BINARY_DIR})
set_tests_properties(example_echo_find_package PROPERTIES LABELS "consumer;example" RUN_SERIAL TRUE)
add_test(NAME consumer_library_only COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/consumer/library_only.sh ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/library_only)
set_tests_properties(consumer_library_only PROPERTIES LABELS consumer)
