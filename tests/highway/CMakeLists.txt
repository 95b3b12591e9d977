neuroaction_test(highway_golden_test SOURCES golden_replay_test.cc LIBS neuroaction_scenario)
# The golden data checks the simulator link-time optimised, as the shipped
# binaries link it (common/highway/CMakeLists.txt).
set_property(TARGET highway_golden_test PROPERTY NEUROACTION_LTO ON)
neuroaction_test(highway_reset_test SOURCES reset_test.cc LIBS neuroaction_scenario)
neuroaction_test(highway_numerics_test SOURCES numerics_test.cc LIBS neuroaction_highway)
neuroaction_test(highway_collision_test SOURCES collision_test.cc LIBS neuroaction_highway)
neuroaction_test(highway_lane_occupancy_test SOURCES lane_occupancy_test.cc LIBS neuroaction_highway)
