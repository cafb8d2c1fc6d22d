sfnn_test(sensor_test SOURCES camera_test.cc noise_test.cc ray_caster_test.cc
          DEPS sfnn::sensor OpenMP::OpenMP_CXX)
