#include "phong/lighting/batch.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace phong {
namespace {

struct RandomScene {
  std::vector<SurfacePoint> points;
  std::vector<Eye> eyes;
  std::vector<Light> lights;
  Material material;
};

// Points on and around the unit sphere, lights of every kind, some coincident with points.
RandomScene random_scene(unsigned seed, std::size_t count) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-1, 1);
  RandomScene s;
  for (std::size_t i = 0; i < count; ++i) {
    Vec3 p{u(rng), u(rng), u(rng)};
    Vec3 n = i % 17 == 0 ? Vec3{} : Vec3{u(rng), u(rng), u(rng)};  // some zero normals
    s.points.push_back({p, n, i % 3 == 0 ? Facing::back : Facing::front});
    s.eyes.push_back(
        {{u(rng) * 5, u(rng) * 5, 4 + u(rng)}, normalize_or_zero(Vec3{u(rng), u(rng), 1})});
  }
  Light directional;
  directional.type = LightType::directional;
  directional.direction = normalize_or_zero(Vec3{-1, -1, -0.5f});
  directional.ambient = {0.1f, 0.1f, 0.1f};
  s.lights.push_back(directional);
  Light point;
  point.position = {0.5f, 2, 1};
  point.attenuation = {1, 0.05f, 0.01f};
  s.lights.push_back(point);
  Light coincident = point;  // at the first point: l falls back to n
  coincident.position = s.points[1].position;
  s.lights.push_back(coincident);
  Light spot;
  spot.type = LightType::spot;
  spot.position = {0, 3, 0};
  spot.direction = {0, -1, 0};
  spot.cos_cutoff = cos_deg(40);
  spot.spot_exponent = 16;
  s.lights.push_back(spot);
  spot.spot_exponent = 2.5f;  // fractional: fast_pow
  spot.cos_cutoff = cos_deg(90);
  s.lights.push_back(spot);
  s.material.specular = {0.6f, 0.5f, 0.4f};
  s.material.shininess = 32;
  s.material.emissive = {0.01f, 0.02f, 0.03f};
  return s;
}

std::vector<LightingOptions> every_rule_set() {
  std::vector<LightingOptions> out;
  for (Profile p : {Profile::notes, Profile::opengl, Profile::mesa}) {
    LightingOptions o = profile_options(p);
    out.push_back(o);
    o.specular = SpecularModel::phong;
    o.fresnel = Fresnel::schlick;
    o.sides = Sides::two;
    out.push_back(o);
    o.fresnel = Fresnel::schlick_view;
    o.clamp = ColorClamp::none;
    out.push_back(o);
  }
  return out;
}

TEST(LightingBatch, EqualsEvaluateLightingPerPointOnEveryTarget) {
  // 1001 points: whole groups of every lane width and a partial last one.
  RandomScene s = random_scene(7, 1001);
  for (SimdTarget target : supported_simd_targets())
    for (const LightingOptions& o : every_rule_set())
      for (bool eye_per_point : {false, true}) {
        std::span<const Eye> eyes =
            eye_per_point ? std::span<const Eye>(s.eyes) : std::span<const Eye>(s.eyes.data(), 1);
        std::vector<Color> out(s.points.size());
        evaluate_lighting_batch(s.points, eyes, s.material, s.lights, o, out, target);
        float worst = 0;
        for (std::size_t i = 0; i < s.points.size(); ++i) {
          Color expected =
              evaluate_lighting(s.points[i], eyes[eye_per_point ? i : 0], s.material, s.lights, o);
          for (std::size_t k = 0; k < 3; ++k)
            worst = std::max(worst, std::abs(out[i][k] - expected[k]));
        }
        EXPECT_LE(worst, 1e-6f) << simd_target_name(target);
      }
}

TEST(LightingBatch, GivesTheSameBitsOnEveryTarget) {
  // Every target performs the same IEEE operations (no fused multiply-add, no approximations),
  // so the results are identical, not merely close: for whole shininess, odd and even, and for
  // fractional and large ones (fast_pow), with Blinn (from the squared cosine) and Phong.
  RandomScene s = random_scene(11, 333);
  for (float shininess : {32.0f, 33.0f, 37.3f, 96.078431f, 300.0f, 1000.3f})
    for (SpecularModel model : {SpecularModel::blinn, SpecularModel::phong}) {
      s.material.shininess = shininess;
      LightingOptions o = profile_options(Profile::notes);
      o.specular = model;
      std::vector<Color> reference(s.points.size()), out(s.points.size());
      evaluate_lighting_batch(s.points, std::span(s.eyes.data(), 1), s.material, s.lights, o,
                              reference, SimdTarget::scalar);
      for (SimdTarget target : supported_simd_targets()) {
        evaluate_lighting_batch(s.points, std::span(s.eyes.data(), 1), s.material, s.lights, o, out,
                                target);
        for (std::size_t i = 0; i < out.size(); ++i)
          ASSERT_EQ(out[i], reference[i])
              << simd_target_name(target) << " point " << i << " shininess " << shininess;
      }
    }
}

TEST(LightingBatch, GivesTheSameBitsOnEveryTargetForEveryCountOfPoints) {
  // Every length of a call's last group: a kernel of register pairs ends with a padded pair or
  // with one register of it (shade_points.cpp), and both must be the scalar bits.
  // Before each call, other points through the scalar kernel: a point the target failed to
  // write would show their colour, not the right one left in the batch's buffers by the call
  // before.
  RandomScene s = random_scene(13, 70), other = random_scene(17, 70);
  LightingOptions o = profile_options(Profile::notes);
  for (std::size_t count = 1; count <= s.points.size(); ++count) {
    const std::span<const SurfacePoint> points(s.points.data(), count);
    std::vector<Color> reference(count), out(count);
    evaluate_lighting_batch(points, std::span(s.eyes.data(), 1), s.material, s.lights, o, reference,
                            SimdTarget::scalar);
    for (SimdTarget target : supported_simd_targets()) {
      evaluate_lighting_batch(std::span<const SurfacePoint>(other.points.data(), count),
                              std::span(other.eyes.data(), 1), other.material, other.lights, o, out,
                              SimdTarget::scalar);
      evaluate_lighting_batch(points, std::span(s.eyes.data(), 1), s.material, s.lights, o, out,
                              target);
      for (std::size_t i = 0; i < count; ++i)
        ASSERT_EQ(out[i], reference[i])
            << simd_target_name(target) << ", " << count << " points, point " << i;
    }
  }
}

TEST(LightingKernel, AnExponentPerPointGivesEachPointTheBitsOfItsOwnExponent) {
  // A shininess map gives every point its own f (PointArrays::shininess): each lane picks as the
  // equation does with one exponent (squaring for whole f to 256, odd ones from h.n itself under
  // Blinn, fast_pow for the rest), so a point's colour is the bits one point of that exponent
  // gets alone. Exponents of every kind side by side in each group, every count of points.
  RandomScene s = random_scene(19, 3001);
  const float kinds[] = {0, 1, 2, 3, 31, 32, 37.3f, 96.078431f, 255, 256, 257, 300, 1000.3f, 0.5f};
  std::vector<float> shininess(s.points.size());
  for (std::size_t i = 0; i < shininess.size(); ++i)
    shininess[i] = kinds[(i * 5) % std::size(kinds)];
  std::vector<float> position[3], normal[3], back, color[3];
  for (int k = 0; k < 3; ++k) {
    for (const SurfacePoint& p : s.points) {
      position[k].push_back(p.position[std::size_t(k)]);
      normal[k].push_back(p.normal[std::size_t(k)]);
    }
    color[k].resize(s.points.size());
  }
  for (const SurfacePoint& p : s.points) back.push_back(p.facing == Facing::back ? 1.0f : 0.0f);
  PointArrays in;
  ShadedArrays out;
  for (int k = 0; k < 3; ++k) {
    in.position[k] = position[k].data();
    in.normal[k] = normal[k].data();
    out.color[k] = color[k].data();
  }
  in.back = back.data();
  in.shininess = shininess.data();
  for (SpecularModel model : {SpecularModel::blinn, SpecularModel::phong}) {
    LightingOptions o = profile_options(Profile::notes);
    o.specular = model;
    std::vector<Color> reference(s.points.size());
    for (std::size_t i = 0; i < s.points.size(); ++i) {
      Material m = s.material;
      m.shininess = shininess[i];
      Color one;
      evaluate_lighting_batch(std::span(&s.points[i], 1), std::span(s.eyes.data(), 1), m, s.lights,
                              o, std::span(&one, 1), SimdTarget::scalar);
      reference[i] = one;
    }
    for (SimdTarget target : supported_simd_targets())
      for (std::size_t count : {s.points.size(), std::size_t(5), std::size_t(23)}) {
        lighting_kernel(target).shade_points(in, count, s.eyes[0], s.material, s.lights, o, out);
        for (std::size_t i = 0; i < count; ++i)
          ASSERT_EQ((Color{color[0][i], color[1][i], color[2][i]}), reference[i])
              << simd_target_name(target) << " point " << i << " of " << count << ", f "
              << shininess[i] << (model == SpecularModel::blinn ? " Blinn" : " Phong");
      }
  }
}

TEST(LightingBatch, ParsesTheTargetNamesOfPhongSimd) {
  EXPECT_EQ(parse_simd_target("avx512"), SimdTarget::avx512);
  EXPECT_EQ(parse_simd_target("scalar"), SimdTarget::scalar);
  EXPECT_EQ(parse_simd_target("automatic"), SimdTarget::automatic);
  EXPECT_FALSE(parse_simd_target("avx1024").has_value());
  EXPECT_FALSE(parse_simd_target("").has_value());
  // Every name of the one list parses back to its target, and the help text lists them all.
  std::string joined;
  for (const SimdTargetName& t : kSimdTargets) {
    EXPECT_EQ(parse_simd_target(t.name), t.target) << t.name;
    EXPECT_EQ(simd_target_name(t.target), t.name);
    joined += (joined.empty() ? "" : "|") + std::string(t.name);
  }
  EXPECT_EQ(simd_target_names(), joined);
  EXPECT_EQ(simd_target_names(), "scalar|sse4|avx2|avx512");
  EXPECT_STREQ(simd_target_name(SimdTarget::automatic), "automatic");
  // A dispatching build lists scalar first; a single-target build (PHONG_SIMD_DISPATCH=OFF)
  // lists only its own kernel, as automatic.
  std::vector<SimdTarget> targets = supported_simd_targets();
  ASSERT_FALSE(targets.empty());
  if (targets.size() > 1) {
    EXPECT_EQ(targets.front(), SimdTarget::scalar);
    for (std::size_t i = 1; i < targets.size(); ++i)
      EXPECT_LT(int(targets[i - 1]), int(targets[i])) << "narrowest to widest, as kSimdTargets";
  }
  for (SimdTarget t : targets) {
    EXPECT_EQ(resolve_simd_target(t), t);
    EXPECT_EQ(lighting_kernel(t).target, t);
  }
}

}  // namespace
}  // namespace phong
