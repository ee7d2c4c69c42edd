# Embeds src/sim/default_arena.yaml in robocop_sim as a raw string literal
# (generated header default_arena_yaml.h); editing the YAML re-runs CMake.
set(_robocop_default_yaml ${CMAKE_CURRENT_LIST_DIR}/default_arena.yaml)
file(READ ${_robocop_default_yaml} ROBOCOP_DEFAULT_ARENA_YAML)
string(FIND "${ROBOCOP_DEFAULT_ARENA_YAML}" ")robocop_arena\"" _robocop_bad_delim)
if(NOT _robocop_bad_delim EQUAL -1)
  message(FATAL_ERROR "default_arena.yaml contains the raw-string delimiter )robocop_arena\"")
endif()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_robocop_default_yaml})
configure_file(${CMAKE_CURRENT_LIST_DIR}/default_arena_yaml.h.in
               ${CMAKE_CURRENT_BINARY_DIR}/generated/sim/default_arena_yaml.h @ONLY)
target_include_directories(robocop_sim PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
