# The C99 wire protocol, built for the host here; the firmware build compiles
# the same sources with avr-gcc (firmware/CMakeLists.txt).
add_library(robocop_protocol STATIC rp_crc16.c rp_frame.c rp_msg.c)
target_include_directories(robocop_protocol PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR})
target_compile_options(robocop_protocol PRIVATE ${ROBOCOP_WARNINGS})
set_target_properties(robocop_protocol PROPERTIES C_STANDARD 99 C_EXTENSIONS OFF)

# The firmware's protocol handler (firmware/fw_link.c) compiled for the host,
# for the link tests and the firmware-decoder fuzz target. The fw_hw_* hooks
# are supplied by whoever links it.
add_library(robocop_fw_link_host STATIC ${PROJECT_SOURCE_DIR}/firmware/fw_link.c)
target_include_directories(robocop_fw_link_host PUBLIC ${PROJECT_SOURCE_DIR}/firmware ${PROJECT_SOURCE_DIR})
target_link_libraries(robocop_fw_link_host PUBLIC robocop_protocol)
target_compile_options(robocop_fw_link_host PRIVATE ${ROBOCOP_WARNINGS})
set_target_properties(robocop_fw_link_host PROPERTIES C_STANDARD 99 C_EXTENSIONS OFF)
