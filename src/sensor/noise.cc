#include "sensor/noise.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/random.h"
#include "core/types.h"
#include "world/mesh.h"

namespace sfnn::sensor {
namespace {

std::unique_ptr<NoiseModel> make_none(const MapReader* /*params*/) {
  return std::make_unique<NoNoise>();
}

std::unique_ptr<NoiseModel> make_structured_light(const MapReader* params) {
  if (!params) return std::make_unique<StructuredLightNoise>();
  return std::make_unique<StructuredLightNoise>(StructuredLightNoise::read_params(*params));
}

std::string joined_names() {
  std::string names;
  for (const auto& model : noise_models()) {
    if (!names.empty()) names += ", ";
    names += model.name;
  }
  return names;
}

}  // namespace

const std::vector<NoiseModelInfo>& noise_models() {
  // One line per model; the first is the default.
  static const std::vector<NoiseModelInfo> kModels = {
      {"none", "ideal depth, as the paper's Experiment 1", &make_none},
      {"structured_light", "axial noise, dropouts, rust and quantisation (Experiment 2)",
       &make_structured_light},
  };
  return kModels;
}

std::vector<std::string> noise_model_names() {
  std::vector<std::string> names;
  for (const auto& model : noise_models()) names.emplace_back(model.name);
  return names;
}

std::unique_ptr<NoiseModel> make_noise_model(const std::string& name) {
  for (const auto& model : noise_models()) {
    if (name == model.name) return model.make(nullptr);
  }
  throw UsageError("unknown noise model '" + name + "' (known: " + joined_names() + ")");
}

std::unique_ptr<NoiseModel> read_noise_model(const ConfigNode& noise_node) {
  const MapReader map(noise_node);
  const std::string name = map.choice("model", noise_model_names());
  std::unique_ptr<NoiseModel> model;
  for (const auto& info : noise_models()) {
    if (name == info.name) model = info.make(&map);
  }
  map.finish();
  return model;
}

std::unique_ptr<NoiseModel> load_noise_model(const std::string& path) {
  return read_noise_model(read_section(ConfigNode::parse_file(path), "noise"));
}

StructuredLightNoise::Params StructuredLightNoise::read_params(const MapReader& map) {
  Params p;
  if (const auto sigma = map.find("axial_sigma")) {
    const MapReader s(*sigma);
    p.sigma_constant =
        s.number_or("constant", NumberRule::non_negative("metres"), p.sigma_constant);
    p.sigma_quadratic = s.number_or(
        "quadratic", NumberRule::non_negative("metres per square metre"), p.sigma_quadratic);
    p.sigma_reference_depth =
        s.number_or("reference_depth", NumberRule::non_negative("metres"), p.sigma_reference_depth);
    p.sigma_angular = s.number_or("angular", NumberRule::non_negative("metres"), p.sigma_angular);
    s.finish();
  }
  if (const auto grazing = map.find("grazing_dropout")) {
    const MapReader g(*grazing);
    p.grazing_start_deg =
        g.number_or("start_deg", NumberRule::between(0, 90, "degrees"), p.grazing_start_deg);
    p.grazing_full_deg =
        g.number_or("full_deg", NumberRule::between(0, 90, "degrees"), p.grazing_full_deg);
    if (p.grazing_full_deg <= p.grazing_start_deg) {
      g.get("full_deg").fail_expected("an angle above 'start_deg'");
    }
    g.finish();
  }
  p.rust_dropout =
      map.number_or("rust_dropout", NumberRule::between(0, 1, "probability"), p.rust_dropout);
  p.random_dropout =
      map.number_or("random_dropout", NumberRule::between(0, 1, "probability"), p.random_dropout);
  if (const auto q = map.find("quantisation")) {
    const MapReader m(*q);
    p.focal_px = m.number_or("focal_px", NumberRule::positive("pixels"), p.focal_px);
    p.baseline = m.number_or("baseline", NumberRule::positive("metres"), p.baseline);
    p.subpixel = m.number_or("subpixel", NumberRule::between(0, 1, "pixels (0 = off)"), p.subpixel);
    m.finish();
  }
  return p;
}

double StructuredLightNoise::axial_sigma(double depth, double incidence) const {
  const auto& p = params_;
  const double dz = depth - p.sigma_reference_depth;
  const double theta = std::min(std::abs(incidence), 0.5 * kPi - 1e-3);
  const double angle_term = theta * theta / ((0.5 * kPi - theta) * (0.5 * kPi - theta));
  return p.sigma_constant + p.sigma_quadratic * dz * dz +
         p.sigma_angular / std::sqrt(std::max(depth, 1e-3)) * angle_term;
}

double StructuredLightNoise::dropout_probability(double incidence, bool rust) const {
  const auto& p = params_;
  const double start = deg_to_rad(p.grazing_start_deg), full = deg_to_rad(p.grazing_full_deg);
  const double grazing = std::clamp((incidence - start) / (full - start), 0.0, 1.0);
  double keep = (1.0 - grazing) * (1.0 - p.random_dropout);
  if (rust) keep *= 1.0 - p.rust_dropout;
  return 1.0 - keep;
}

double StructuredLightNoise::dropout_probability_cos(double incidence_cos, bool rust) const {
  return dropout_probability_cos(incidence_cos, rust,
                                 std::cos(deg_to_rad(params_.grazing_start_deg)));
}

double StructuredLightNoise::dropout_probability_cos(double incidence_cos, bool rust,
                                                     double start_cos) const {
  // Only the grazing ramp needs the angle; skip the acos for the many pixels below it.
  if (incidence_cos >= start_cos) return dropout_probability(0.0, rust);
  return dropout_probability(std::acos(std::clamp(incidence_cos, -1.0, 1.0)), rust);
}

double StructuredLightNoise::quantise(double depth) const {
  const auto& p = params_;
  if (p.subpixel <= 0.0 || depth <= 0.0) return depth;
  const double fb = p.focal_px * p.baseline;
  const double disparity = std::round(fb / depth / p.subpixel) * p.subpixel;
  return disparity > 0.0 ? fb / disparity : 0.0;
}

void StructuredLightNoise::apply(Scan& scan, std::uint64_t seed) const {
  auto& depth = scan.image.depth;
  const auto& k = scan.image.intrinsics;
  const auto n = static_cast<std::int64_t>(depth.size());
  const auto rust = static_cast<std::uint8_t>(world::Material::kRust);
  const double start_cos = std::cos(deg_to_rad(params_.grazing_start_deg));
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < n; ++i) {
    const double z = depth[i];
    if (z <= 0.0) continue;
    Rng rng(derive_seed(seed, static_cast<std::uint64_t>(i)));
    const double cos_theta = scan.incidence_cos[i];
    if (rng.uniform() < dropout_probability_cos(cos_theta, scan.material[i] == rust, start_cos)) {
      depth[i] = 0.0f;
      continue;
    }
    const double theta = std::acos(std::min(1.0, cos_theta));
    const double noisy = quantise(z + axial_sigma(z, theta) * rng.normal());
    depth[i] = (noisy >= k.min_range && noisy <= k.max_range) ? static_cast<float>(noisy) : 0.0f;
  }
}

}  // namespace sfnn::sensor
