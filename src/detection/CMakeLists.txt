find_package(OpenCV REQUIRED COMPONENTS core imgproc)

# The detectors: they see planes and pixel masks only (never world/ or scan labels).
sfnn_library(detection
  SOURCES
    detection_params.cc
    detector.cc
    manhole_detector.cc
    tunnel_detector.cc
  PUBLIC_DEPS sfnn::core sfnn::perception
  PRIVATE_DEPS opencv_core opencv_imgproc)
target_include_directories(sfnn_detection SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})

# Scoring against ground truth, a separate library so that detection cannot reach it.
sfnn_library(detection_scoring
  SOURCES scoring.cc
  PUBLIC_DEPS sfnn::detection sfnn::world sfnn::sensor)
