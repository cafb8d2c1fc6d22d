sfnn_test(core_test SOURCES config_test.cc files_test.cc format_test.cc label_image_test.cc name_table_test.cc random_test.cc types_test.cc DEPS sfnn::core)
