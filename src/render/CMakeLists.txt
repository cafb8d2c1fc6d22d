find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
# OSMesa for offscreen snapshots; libGL is not linked (DEPENDENCIES.md).
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)

sfnn_library(render
  SOURCES image_io.cc snapshot.cc
  PUBLIC_DEPS sfnn::core sfnn::sensor
  PRIVATE_DEPS opencv_core opencv_imgproc opencv_imgcodecs PkgConfig::OSMESA)
target_include_directories(sfnn_render SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
