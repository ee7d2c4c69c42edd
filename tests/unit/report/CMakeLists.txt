# src/report's tests, in two executables:
#  - robocop_report_tests: the library alone (plots, page, recorder, annotated
#    frames), linked without the simulator or the mission;
#  - robocop_report_cli_tests: `robocop sim --record/--view` and `eval
#    --record-worst` end to end — the report in headless Chromium, the live
#    view under Xvfb with xdotool (each skipped, saying why, where the tool is missing).
file(GLOB report_test_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
set(report_cli_test_srcs ${CMAKE_CURRENT_SOURCE_DIR}/test_record_cli.cpp ${CMAKE_CURRENT_SOURCE_DIR}/test_live_view_cli.cpp
                         ${CMAKE_CURRENT_SOURCE_DIR}/test_run_record_cli.cpp)
list(REMOVE_ITEM report_test_srcs ${report_cli_test_srcs})

add_executable(robocop_report_tests ${report_test_srcs})
target_link_libraries(robocop_report_tests PRIVATE robocop_report GTest::gtest_main)
target_compile_options(robocop_report_tests PRIVATE ${ROBOCOP_WARNINGS})
gtest_discover_tests(robocop_report_tests DISCOVERY_TIMEOUT 60)

if(TARGET robocop)
  add_executable(robocop_report_cli_tests ${report_cli_test_srcs})
  target_link_libraries(robocop_report_cli_tests PRIVATE nlohmann_json::nlohmann_json ${OpenCV_LIBS} GTest::gtest_main)
  target_include_directories(robocop_report_cli_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_options(robocop_report_cli_tests PRIVATE ${ROBOCOP_WARNINGS})
  target_compile_definitions(robocop_report_cli_tests PRIVATE
    ROBOCOP_EXE="$<TARGET_FILE:robocop>"
    ROBOCOP_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data"
    ROBOCOP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(robocop_report_cli_tests robocop)
  gtest_discover_tests(robocop_report_cli_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endif()
