sfnn_test(mapping_test SOURCES occupancy_map_test.cc DEPS sfnn::mapping sfnn::sensor sfnn::world)

# The PLY opens in a real peer (Open3D, Debian's python3-open3d).
add_test(NAME mapping.ply_opens_in_open3d
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/ply_open3d_test.py $<TARGET_FILE:sfnn-bench>
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(mapping.ply_opens_in_open3d PROPERTIES TIMEOUT 300)
