# The real robot's edges: the serial port and the wire protocol robot, the
# camera (cv::VideoCapture set up for colour tracking) and an MJPEG-over-HTTP
# camera server. Depends on protocol/, robot/ (the camera section) and common/.
robocop_add_library(robocop_io ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(robocop_io PUBLIC robocop_protocol robocop_robot robocop_common ${OpenCV_LIBS} Threads::Threads)
