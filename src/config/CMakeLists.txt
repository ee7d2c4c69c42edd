# Configuration files: strict YAML reading with positions, the field schemas
# written once (schema.h), atomic writing, and the robot description file
# (robot.yaml). Depends on robot/ and common/.
robocop_add_library(robocop_config ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(robocop_config PUBLIC robocop_robot robocop_common yaml-cpp)
