# Firmware in the loop: the real AVR firmware under libsimavr (needs the
# simavr pkg-config modules and libelf).
if(NOT SIMAVR_FOUND OR NOT ELF_LIB)
  message(WARNING "libsimavr or libelf missing: robocop_fil (firmware in the loop) is not built")
  return()
endif()
robocop_add_library(robocop_fil ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(robocop_fil PUBLIC robocop_io robocop_sim PkgConfig::SIMAVR ${ELF_LIB} util)
# Lets optional users (apps/cmd_sim.cpp) compile the --firmware path only when FIL exists.
target_compile_definitions(robocop_fil PUBLIC ROBOCOP_HAVE_FIL=1)
