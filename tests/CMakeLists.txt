include(GoogleTest)

# One test executable per area of src/, linked to that area's library (and
# what its fixtures need), so that a test reaches only what its area may.
function(dampsel_add_test name)
  cmake_parse_arguments(T "" "" "LINK" ${ARGN})
  add_executable(${name} ${T_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE ${T_LINK} GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE DAMPSEL_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
                                             DAMPSEL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

dampsel_add_test(common_test common/text_test.cpp common/output_file_test.cpp common/units_test.cpp LINK dampsel_common)
dampsel_add_test(model_test model/quarter_car_test.cpp LINK dampsel_model)
dampsel_add_test(lti_test lti/state_space_test.cpp LINK dampsel_control)
dampsel_add_test(control_test control/rational_test.cpp control/h2_synthesis_test.cpp control/impedance_test.cpp
                 LINK dampsel_control)
dampsel_add_test(sim_test sim/closed_loop_test.cpp sim/discretize_test.cpp sim/ride_simulation_test.cpp LINK dampsel_sim)
dampsel_add_test(report_test report/paper_test.cpp report/json_test.cpp report/svg_test.cpp report/html_reports_test.cpp report/rank_json_test.cpp report/output_test.cpp
                 LINK dampsel_report dampsel_cli)  # the HTML reports are checked as the commands write them
add_dependencies(report_test catalogue)
dampsel_add_test(damper_test damper/adjustable_test.cpp damper/curve_test.cpp damper/dyno_test.cpp damper/fit_test.cpp LINK dampsel_damper
                 Ceres::ceres)
dampsel_add_test(catalogue_test catalogue/catalogue_test.cpp catalogue/curve_file_test.cpp catalogue/database_test.cpp
                 catalogue/dyno_file_test.cpp catalogue/exchange_test.cpp
                 LINK dampsel_catalogue)
target_link_libraries(catalogue_test PRIVATE SQLite::SQLite3)
dampsel_add_test(cli_test cli/catalogue_cli_test.cpp cli/cli_test.cpp cli/ride_cli_test.cpp cli/rig_cli_test.cpp LINK dampsel_cli)
add_dependencies(cli_test catalogue)
dampsel_add_test(ride_test ride/iso2631_test.cpp ride/measured_test.cpp ride/linearization_catalogue_test.cpp ride/stochastic_test.cpp
                 LINK dampsel_ride dampsel_catalogue)
dampsel_add_test(verify_test verify/emulation_test.cpp LINK dampsel_verify)
dampsel_add_test(road_test road/road_test.cpp LINK dampsel_road)
dampsel_add_test(optimize_test optimize/minimize_test.cpp LINK dampsel_optimize)
dampsel_add_test(rank_test rank/rank_test.cpp rank/screening_test.cpp rank/ideal_test.cpp rank/decision_test.cpp LINK dampsel_rank dampsel_catalogue)
dampsel_add_test(rig_test rig/fit_test.cpp rig/record_test.cpp rig/match_test.cpp LINK dampsel_rig dampsel_verify)

add_subdirectory(fuzz)
