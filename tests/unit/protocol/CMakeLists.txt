add_executable(test_protocol test_crc16.cpp test_frame.cpp test_msg.cpp test_bit_errors.cpp)
target_link_libraries(test_protocol PRIVATE robocop_protocol GTest::gtest_main)
target_compile_options(test_protocol PRIVATE ${ROBOCOP_WARNINGS})
gtest_discover_tests(test_protocol)
