# Recorded runs and the live view, for any world (the simulator's --record
# and --view, a real robot's run): tick and event logs, the annotated video,
# SVG plots, report.html, the highgui window. Takes plain values (frames,
# vision's targets, time series, events): never the simulator or the mission
# (tests/CMakeLists.txt checks the link, tests/layering.sh the includes).
robocop_add_library(robocop_report ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(robocop_report PUBLIC robocop_vision robocop_config robocop_common nlohmann_json::nlohmann_json ${OpenCV_LIBS})
