#include "detection/detector.h"

#include "core/timer.h"

namespace sfnn::detection {

FrameDetection detect(const perception::PlaneFrame& frame, const DetectionParams& params,
                      const std::optional<Vec3>& known_tunnel_axis) {
  FrameDetection result;
  Stopwatch clock;
  result.tunnel = detect_tunnel(frame.planes, frame.X_WC.linear().col(2), params.tunnel);
  result.times.tunnel = clock.seconds() * 1e3;
  clock.restart();
  std::optional<Vec3> axis = known_tunnel_axis;
  if (result.tunnel.found()) axis = result.tunnel.axis;
  result.manhole = detect_manhole(frame, axis, params.manhole);
  result.times.manhole = clock.seconds() * 1e3;
  return result;
}

}  // namespace sfnn::detection
