# Whole-stack tests: the files' keys against the simulator, the brain and vision.
add_executable(robocop_every_key_tests test_every_key.cpp key_probes.cpp)
target_link_libraries(robocop_every_key_tests PRIVATE robocop_control robocop_sim robocop_vision GTest::gtest_main)
target_compile_options(robocop_every_key_tests PRIVATE ${ROBOCOP_WARNINGS})
gtest_discover_tests(robocop_every_key_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
