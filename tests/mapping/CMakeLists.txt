sfnn_test(mapping_test SOURCES occupancy_map_test.cc DEPS sfnn::mapping sfnn::sensor sfnn::world)
