sfnn_test(render_test SOURCES snapshot_test.cc DEPS sfnn::render sfnn::world)
