#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/config.h"
#include "sensor/scan.h"

namespace sfnn::sensor {

// Corrupts a rendered scan's depth the way a real sensor would. A model may read the scan's
// ground-truth channels (incidence, material): it is part of the simulated sensor.
class NoiseModel {
 public:
  virtual ~NoiseModel() = default;
  virtual std::string name() const = 0;
  // Changes scan.image.depth in place. The same seed gives the same bytes for any thread count:
  // every pixel draws from its own stream derived from (seed, pixel index).
  virtual void apply(Scan& scan, std::uint64_t seed) const = 0;
};

// Builds a model by name. `params` is the `noise:` map of a config file (its `model` key already
// read), or null for the model's defaults; the factory reads its own keys from it.
using NoiseFactory = std::unique_ptr<NoiseModel> (*)(const MapReader* params);

struct NoiseModelInfo {
  const char* name;
  const char* summary;
  NoiseFactory make;
};

// Every registered model, in a fixed order.
const std::vector<NoiseModelInfo>& noise_models();
std::vector<std::string> noise_model_names();

// The named model with its defaults; throws UsageError listing the known names.
std::unique_ptr<NoiseModel> make_noise_model(const std::string& name);
// Reads a `noise:` map: `model: NAME` and that model's parameters.
std::unique_ptr<NoiseModel> read_noise_model(const ConfigNode& noise_node);
// Reads a noise config file ({noise: ...}).
std::unique_ptr<NoiseModel> load_noise_model(const std::string& path);

// The ideal scan of the paper's Experiment 1: depth unchanged.
class NoNoise final : public NoiseModel {
 public:
  std::string name() const override { return "none"; }
  void apply(Scan& /*scan*/, std::uint64_t /*seed*/) const override {}
};

// A structured-light depth camera (PrimeSense/Structure Sensor class) for emulating the paper's
// Experiment 2: axial Gaussian noise growing with depth and incidence angle (the form of Nguyen,
// Izadi and Lovell 2012), dropouts at grazing incidence, on rust and at random, and depth
// quantised on the disparity lattice. Readings pushed out of range by the noise are dropped.
class StructuredLightNoise final : public NoiseModel {
 public:
  struct Params {
    // sigma(z, theta) = constant + quadratic (z - reference_depth)^2
    //                   + angular / sqrt(z) * theta^2 / (pi/2 - theta)^2      [m]
    double sigma_constant = 0.0012;
    double sigma_quadratic = 0.0019;
    double sigma_reference_depth = 0.4;
    double sigma_angular = 0.0001;
    // Dropout probability rises linearly from 0 at start to 1 at full incidence.
    double grazing_start_deg = 70.0;
    double grazing_full_deg = 85.0;
    double rust_dropout = 0.5;    // probability of no reading on a rusty surface
    double random_dropout = 0.0;  // on any surface
    // Disparity d = focal * baseline / z is rounded to multiples of `subpixel` pixels;
    // subpixel = 0 turns quantisation off.
    double focal_px = 577.3;
    double baseline = 0.075;
    double subpixel = 0.125;
  };

  StructuredLightNoise() = default;
  explicit StructuredLightNoise(const Params& params) : params_(params) {}
  static Params read_params(const MapReader& map);

  std::string name() const override { return "structured_light"; }
  void apply(Scan& scan, std::uint64_t seed) const override;

  const Params& params() const { return params_; }
  double axial_sigma(double depth, double incidence) const;
  double dropout_probability(double incidence, bool rust) const;
  // The same from the cosine of the incidence angle (what a Scan holds), without an acos.
  double dropout_probability_cos(double incidence_cos, bool rust) const;
  double quantise(double depth) const;

 private:
  // dropout_probability_cos() given the cosine of grazing_start_deg, which apply() takes once.
  double dropout_probability_cos(double incidence_cos, bool rust, double start_cos) const;

  Params params_;
};

}  // namespace sfnn::sensor
