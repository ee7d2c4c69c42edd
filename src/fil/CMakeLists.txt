# Firmware in the loop: the real AVR firmware under libsimavr (needs the
# simavr pkg-config modules and libelf). Two libraries:
#   robocop_avr  the firmware alone (AvrSim, its pins, its USART on a ByteLink
#                or a pty, paced to the wall clock), free of the simulator, so
#                the real robot's tests (tests/unit/run) drive it without it;
#   robocop_fil  the firmware as the simulator's motors (FirmwareActuation,
#                WorldOnPty), which links robocop_sim.
if(NOT SIMAVR_FOUND OR NOT ELF_LIB)
  message(WARNING "libsimavr or libelf missing: robocop_fil (firmware in the loop) is not built")
  return()
endif()
set(dir ${CMAKE_CURRENT_SOURCE_DIR})
add_library(robocop_avr STATIC ${dir}/avr_sim.cpp ${dir}/pty_bridge.cpp ${dir}/simavr_link.cpp ${dir}/timer1_pwm.cpp
                               ${dir}/robot_outputs.cpp ${dir}/paced_firmware.cpp)
add_library(robocop_fil STATIC ${dir}/firmware_actuation.cpp ${dir}/world_on_pty.cpp)
foreach(lib robocop_avr robocop_fil)
  target_include_directories(${lib} PUBLIC ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR})
  target_compile_options(${lib} PRIVATE ${ROBOCOP_WARNINGS})
endforeach()
target_link_libraries(robocop_avr PUBLIC robocop_io robocop_common PkgConfig::SIMAVR ${ELF_LIB} util)
target_link_libraries(robocop_fil PUBLIC robocop_avr robocop_io robocop_sim ${OpenCV_LIBS})
# Lets optional users (apps/cmd_sim.cpp) compile the --firmware path only when FIL exists.
target_compile_definitions(robocop_fil PUBLIC ROBOCOP_HAVE_FIL=1)
# Every source of this folder belongs to one of the two.
file(GLOB all_srcs CONFIGURE_DEPENDS ${dir}/*.cpp)
get_target_property(avr_srcs robocop_avr SOURCES)
get_target_property(fil_srcs robocop_fil SOURCES)
foreach(f ${all_srcs})
  if(NOT f IN_LIST avr_srcs AND NOT f IN_LIST fil_srcs)
    message(FATAL_ERROR "src/fil: ${f} is in neither robocop_avr nor robocop_fil (src/fil/CMakeLists.txt)")
  endif()
endforeach()
