# The C99 wire protocol, built for the host here; the firmware build compiles
# the same sources with avr-gcc (firmware/CMakeLists.txt).
add_library(robocop_protocol STATIC rp_crc16.c rp_frame.c rp_msg.c)
target_include_directories(robocop_protocol PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR})
target_compile_options(robocop_protocol PRIVATE ${ROBOCOP_WARNINGS})
set_target_properties(robocop_protocol PROPERTIES C_STANDARD 99 C_EXTENSIONS OFF)
