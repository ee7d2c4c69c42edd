# Host link tests: LinkRobot against the firmware's own protocol handler
# (firmware/fw_link.c compiled for the host), in memory and over a pty; the
# camera source on real video files, image sequences and the MJPEG server.
file(GLOB io_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(test_io ${io_tests} fake_firmware.cpp)
target_link_libraries(test_io PRIVATE robocop_io robocop_fw_link_host GTest::gtest_main util)
target_compile_options(test_io PRIVATE ${ROBOCOP_WARNINGS})
find_program(SOCAT_PROGRAM socat)
if(SOCAT_PROGRAM)
  target_compile_definitions(test_io PRIVATE ROBOCOP_SOCAT="${SOCAT_PROGRAM}")
endif()
# OpenCV probing for cameras leaks in libusb and libgphoto2 (lsan_camera.supp).
gtest_discover_tests(test_io PROPERTIES LABELS io ENVIRONMENT
                     "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan_camera.supp:fast_unwind_on_malloc=0")
