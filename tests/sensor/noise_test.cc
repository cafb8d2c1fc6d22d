#include "sensor/noise.h"

#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstring>

#include "sensor/ray_caster.h"
#include "support/error_matchers.h"
#include "support/test_support.h"
#include "world/mesh.h"

namespace sfnn::sensor {
namespace {

using test::error_of;

// A 20 m x 20 m wall facing the camera at x = distance, all of one material.
world::TriangleMesh wall_at(double distance, world::Material material = world::Material::kSteel) {
  world::TriangleMesh mesh;
  world::MeshBuilder builder(mesh);
  builder.add_quad(Vec3(distance, -10, -10), Vec3(distance, 10, -10), Vec3(distance, 10, 10),
                   Vec3(distance, -10, 10), 1, material);
  return mesh;
}

Scan render_wall(double distance, world::Material material = world::Material::kSteel) {
  const RayCaster caster(wall_at(distance, material));
  return caster.render(Intrinsics::structure_sensor(), look_at(Vec3::Zero(), Vec3::UnitX()));
}

StructuredLightNoise::Params axial_only() {
  StructuredLightNoise::Params p;
  p.subpixel = 0.0;
  p.grazing_start_deg = 89.0;
  p.grazing_full_deg = 90.0;
  p.rust_dropout = 0.0;
  return p;
}

TEST(StructuredLightNoise, AxialErrorMatchesTheModelAtSeveralDepths) {
  const StructuredLightNoise noise(axial_only());
  for (const double distance : {0.8, 1.5, 2.5, 3.2}) {
    const Scan ideal = render_wall(distance);
    Scan noisy = ideal;
    noise.apply(noisy, 42);
    double sum = 0, sum2 = 0, model_var = 0;
    std::size_t n = 0;
    for (std::size_t i = 0; i < ideal.image.depth.size(); ++i) {
      ASSERT_GT(noisy.image.depth[i], 0.0f);
      const double e = noisy.image.depth[i] - static_cast<double>(ideal.image.depth[i]);
      const double sigma = noise.axial_sigma(ideal.image.depth[i], ideal.incidence_angle(i));
      sum += e;
      sum2 += e * e;
      model_var += sigma * sigma;
      ++n;
    }
    const double mean = sum / n;
    const double sd = std::sqrt(sum2 / n - mean * mean);
    const double model_sd = std::sqrt(model_var / n);
    EXPECT_LT(std::abs(mean), 0.1 * model_sd) << "depth " << distance;
    EXPECT_NEAR(sd, model_sd, 0.1 * model_sd) << "depth " << distance;
  }
  // The model itself: 1.2 mm + 1.9 mm/m^2 (z - 0.4)^2 head-on.
  EXPECT_NEAR(noise.axial_sigma(2.4, 0.0), 0.0012 + 0.0019 * 4.0, 1e-12);
}

TEST(StructuredLightNoise, RustDropsReadingsWithItsProbability) {
  StructuredLightNoise::Params p = axial_only();
  p.rust_dropout = 0.5;
  const StructuredLightNoise noise(p);
  Scan rusty = render_wall(1.5, world::Material::kRust);
  Scan steel = render_wall(1.5, world::Material::kSteel);
  noise.apply(rusty, 3);
  noise.apply(steel, 3);
  const double n = static_cast<double>(rusty.image.depth.size());
  const double dropped = 1.0 - rusty.image.valid_count() / n;
  EXPECT_NEAR(dropped, 0.5, 5 * std::sqrt(0.25 / n));
  EXPECT_EQ(steel.image.valid_count(), steel.image.depth.size());
}

TEST(StructuredLightNoise, GrazingIncidenceDropsReadings) {
  // The floor seen at a low angle: incidences from ~60 to ~89 degrees.
  world::TriangleMesh floor;
  world::MeshBuilder(floor).add_quad(Vec3(-50, -50, 0), Vec3(50, -50, 0), Vec3(50, 50, 0),
                                     Vec3(-50, 50, 0), 1);
  const RayCaster caster(floor);
  const Scan ideal =
      caster.render(Intrinsics::structure_sensor(), look_at(Vec3(0, 0, 0.35), Vec3(2, 0, 0.05)));
  StructuredLightNoise::Params p = axial_only();
  p.grazing_start_deg = 70;
  p.grazing_full_deg = 85;
  const StructuredLightNoise noise(p);
  Scan noisy = ideal;
  noise.apply(noisy, 11);
  double expected = 0, variance = 0, observed = 0;
  for (std::size_t i = 0; i < ideal.image.depth.size(); ++i) {
    if (ideal.image.depth[i] <= 0) continue;
    const double q = noise.dropout_probability(ideal.incidence_angle(i), false);
    expected += q;
    variance += q * (1 - q);
    if (noisy.image.depth[i] == 0.0f) observed += 1;
  }
  EXPECT_GT(expected, 1000);  // the view really has grazing pixels
  EXPECT_NEAR(observed, expected,
              5 * std::sqrt(variance) + 50);  // 50: readings pushed out of range
  EXPECT_DOUBLE_EQ(noise.dropout_probability(deg_to_rad(77.5), false), 0.5);
  EXPECT_DOUBLE_EQ(noise.dropout_probability(deg_to_rad(60), false), 0.0);
  EXPECT_DOUBLE_EQ(noise.dropout_probability(deg_to_rad(86), false), 1.0);
}

TEST(StructuredLightNoise, QuantisesOnTheDisparityLattice) {
  StructuredLightNoise::Params p;
  p.sigma_constant = p.sigma_quadratic = p.sigma_angular = 0.0;
  p.rust_dropout = 0.0;
  const StructuredLightNoise noise(p);
  const double fb = p.focal_px * p.baseline;
  Scan scan = render_wall(2.0);
  noise.apply(scan, 1);
  const double steps = fb / 2.0 / p.subpixel;  // disparity of 2 m in 1/8 pixels
  const double expected = fb / (std::round(steps) * p.subpixel);
  EXPECT_NEAR(scan.image.at(320, 240), expected, 1e-5);
  // The lattice spacing at 2 m is z^2 subpixel / (f b) = 11.5 mm.
  EXPECT_NEAR(noise.quantise(2.0 + 0.004), noise.quantise(2.0), 1e-9);
  EXPECT_NEAR(noise.quantise(2.0 + 0.0116) - noise.quantise(2.0), 4.0 * p.subpixel / fb, 1e-3);
}

TEST(StructuredLightNoise, SameSeedSameBytesAnyThreadCount) {
  const Scan ideal = render_wall(2.0, world::Material::kRust);
  const StructuredLightNoise noise;
  Scan a = ideal, b = ideal, c = ideal, d = ideal;
  omp_set_num_threads(1);
  noise.apply(a, 7);
  omp_set_num_threads(2);
  noise.apply(b, 7);
  noise.apply(c, 8);
  noise.apply(d, 7);
  const std::size_t bytes = a.image.depth.size() * sizeof(float);
  EXPECT_EQ(std::memcmp(a.image.depth.data(), b.image.depth.data(), bytes), 0);
  EXPECT_EQ(std::memcmp(b.image.depth.data(), d.image.depth.data(), bytes), 0);
  EXPECT_NE(std::memcmp(b.image.depth.data(), c.image.depth.data(), bytes), 0);
}

TEST(NoiseRegistry, NamesAndDefaults) {
  EXPECT_EQ(noise_model_names(), (std::vector<std::string>{"none", "structured_light"}));
  Scan scan = render_wall(1.0);
  const auto before = scan.image.depth;
  make_noise_model("none")->apply(scan, 1);
  EXPECT_EQ(scan.image.depth, before);
  EXPECT_EQ(error_of([] { make_noise_model("kinect"); }),
            "unknown noise model 'kinect' (known: none, structured_light)");
}

// Every registered model: built by its name and from a config naming it, deterministic in its
// seed, and a depth camera's: no reading where there was none, none outside the camera's range.
TEST(NoiseRegistry, EveryRegisteredModelKeepsTheContract) {
  ASSERT_FALSE(noise_models().empty());
  for (const NoiseModelInfo& info : noise_models()) {
    SCOPED_TRACE(info.name);
    EXPECT_GT(std::strlen(info.summary), 0u);
    const auto model = make_noise_model(info.name);
    EXPECT_EQ(model->name(), info.name);
    EXPECT_EQ(read_noise_model(
                  ConfigNode::parse_string(std::string("model: ") + info.name + "\n", "noise.yaml"))
                  ->name(),
              info.name);
    Scan ideal = render_wall(2.0, world::Material::kRust);
    const int w = ideal.image.width();
    for (std::size_t i = 0; i < ideal.image.depth.size(); ++i) {
      if (static_cast<int>(i % w) < w / 2) ideal.image.depth[i] = 0.0f;  // no reading
    }
    Scan a = ideal, b = ideal;
    model->apply(a, 11);
    model->apply(b, 11);
    EXPECT_EQ(a.image.depth, b.image.depth);
    const Intrinsics& k = ideal.image.intrinsics;
    for (std::size_t i = 0; i < a.image.depth.size(); ++i) {
      const float d = a.image.depth[i];
      if (ideal.image.depth[i] == 0.0f) {
        ASSERT_EQ(d, 0.0f) << "a reading appeared at pixel " << i;
      } else if (d != 0.0f) {
        ASSERT_TRUE(d >= k.min_range && d <= k.max_range) << d << " at pixel " << i;
      }
    }
  }
}

TEST(NoiseRegistry, ShippedConfigEqualsTheDefaults) {
  const auto model = load_noise_model(test::source_path("configs/noise/structured_light.yaml"));
  const auto* sl = dynamic_cast<const StructuredLightNoise*>(model.get());
  ASSERT_NE(sl, nullptr);
  const StructuredLightNoise::Params defaults;
  EXPECT_DOUBLE_EQ(sl->params().sigma_quadratic, defaults.sigma_quadratic);
  EXPECT_DOUBLE_EQ(sl->params().rust_dropout, defaults.rust_dropout);
  EXPECT_DOUBLE_EQ(sl->params().subpixel, defaults.subpixel);
  EXPECT_DOUBLE_EQ(sl->params().grazing_full_deg, defaults.grazing_full_deg);
}

TEST(NoiseRegistry, ConfigErrors) {
  const auto read = [](const std::string& text) {
    return read_noise_model(ConfigNode::parse_string(text, "noise.yaml"));
  };
  EXPECT_EQ(error_of([&] { read("model: kinect\n"); }),
            "noise.yaml:1:8: key 'model': expected one of none, structured_light, got \"kinect\"");
  EXPECT_EQ(error_of([&] { read("model: structured_light\nrust_dropout: 2\n"); }),
            "noise.yaml:2:15: key 'rust_dropout': expected a number from 0 to 1 in probability, "
            "got 2");
  EXPECT_EQ(error_of([&] { read("model: none\nrust_dropout: 0.5\n"); }),
            "noise.yaml:2:1: unknown key 'rust_dropout' (expected one of: model)");
  EXPECT_EQ(error_of([&] {
              read("model: structured_light\ngrazing_dropout: {start_deg: 80, full_deg: 70}\n");
            }),
            "noise.yaml:2:44: key 'grazing_dropout.full_deg': expected an angle above "
            "'start_deg', got 70");
}

}  // namespace
}  // namespace sfnn::sensor
