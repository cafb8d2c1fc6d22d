sfnn_test(detection_test
  SOURCES detection_params_test.cc manhole_detector_test.cc scoring_test.cc tunnel_detector_test.cc
  DEPS sfnn::detection sfnn::detection_scoring sfnn::perception sfnn::sensor sfnn::world)
