find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)

sfnn_library(render
  SOURCES image_io.cc
  PUBLIC_DEPS sfnn::core sfnn::sensor
  PRIVATE_DEPS opencv_core opencv_imgproc opencv_imgcodecs)
target_include_directories(sfnn_render SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
