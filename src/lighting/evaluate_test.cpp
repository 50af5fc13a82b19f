#include "phong/lighting/evaluate.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace phong {
namespace {

// A white, purely diffuse unit material with no ambient or specular unless a test adds them.
Material diffuse_white() {
  Material m;
  m.ambient = {0, 0, 0};
  m.diffuse = {1, 1, 1};
  m.specular = {0, 0, 0};
  return m;
}

LightingOptions no_global_ambient(Profile profile = Profile::notes) {
  LightingOptions o = profile_options(profile);
  o.global_ambient = {0, 0, 0};
  o.clamp = ColorClamp::none;
  return o;
}

Light directional_towards(Vec3 travel) {
  Light light;
  light.type = LightType::directional;
  light.direction = normalize_or_zero(travel);
  return light;
}

Light spot_above(float cutoff_deg, float exponent) {
  Light light;
  light.type = LightType::spot;
  light.position = {0, 5, 0};
  light.direction = {0, -1, 0};
  light.cos_cutoff = cos_deg(cutoff_deg);
  light.spot_exponent = exponent;
  return light;
}

const SurfacePoint kOriginFacingUp{{0, 0, 0}, {0, 1, 0}};
const Eye kEyeAbove{{0, 10, 0}, {0, 1, 0}};

Color shade_one(const SurfacePoint& p, const Eye& e, const Material& m, const Light& light,
                const LightingOptions& o) {
  return evaluate_lighting(p, e, m, std::span(&light, 1), o);
}

TEST(Diffuse, IsHalfAtSixtyDegreesFromTheNormal) {
  float angle = 60 * std::numbers::pi_v<float> / 180;
  Light light = directional_towards({-std::sin(angle), -std::cos(angle), 0});
  Color c = shade_one(kOriginFacingUp, kEyeAbove, diffuse_white(), light, no_global_ambient());
  EXPECT_NEAR(c.r, 0.5f, 1e-6f);
  EXPECT_NEAR(c.g, 0.5f, 1e-6f);
}

TEST(Diffuse, IsZeroForALightBehindTheSurface) {
  Light light = directional_towards({0, 1, 0});
  Color c = shade_one(kOriginFacingUp, kEyeAbove, diffuse_white(), light, no_global_ambient());
  EXPECT_EQ(c, (Color{}));
}

TEST(Ambient, AddsGlobalAndPerLightTermsScaledByRhoA) {
  Material m = diffuse_white();
  m.ambient = {0.5f, 0.5f, 0.5f};
  Light light = directional_towards({0, 1, 0});  // behind: only its ambient reaches the point
  light.ambient = {0.2f, 0.4f, 0.6f};
  LightingOptions o = no_global_ambient();
  o.global_ambient = {0.2f, 0.2f, 0.2f};
  Color c = shade_one(kOriginFacingUp, kEyeAbove, m, light, o);
  EXPECT_NEAR(c.r, 0.5f * 0.2f + 0.5f * 0.2f, 1e-6f);
  EXPECT_NEAR(c.b, 0.5f * 0.2f + 0.5f * 0.6f, 1e-6f);
}

TEST(Emissive, IsAddedUnchanged) {
  Material m = diffuse_white();
  m.emissive = {0.1f, 0.2f, 0.3f};
  Color c = evaluate_lighting(kOriginFacingUp, kEyeAbove, m, {}, no_global_ambient());
  EXPECT_EQ(c, m.emissive);
}

TEST(Attenuation, IsOneForUnitConstantAndFallsWithDistance) {
  EXPECT_EQ(distance_attenuation({1, 0, 0}, 123.0f), 1.0f);
  Attenuation k{1, 0.05f, 0.01f};
  float previous = 2;
  for (float d : {0.0f, 0.5f, 1.0f, 2.0f, 8.0f, 100.0f}) {
    float s = distance_attenuation(k, d);
    EXPECT_LT(s, previous);
    previous = s;
  }
  EXPECT_FLOAT_EQ(distance_attenuation(k, 10), 1 / (1 + 0.5f + 1));
}

TEST(Attenuation, AppliesToAmbientDiffuseAndSpecular) {
  Material m = diffuse_white();
  m.ambient = {1, 1, 1};
  m.specular = {1, 1, 1};
  Light light;
  light.position = {0, 2, 0};
  light.ambient = {1, 1, 1};
  light.attenuation = {0, 0, 1};  // S = 1/4 at d = 2
  auto b =
      explain_lighting(kOriginFacingUp, kEyeAbove, m, std::span(&light, 1), no_global_ambient());
  ASSERT_EQ(b.lights.size(), 1u);
  EXPECT_FLOAT_EQ(b.lights[0].S, 0.25f);
  EXPECT_FLOAT_EQ(b.lights[0].ambient.r, 0.25f);
  EXPECT_FLOAT_EQ(b.lights[0].diffuse.r, 0.25f);
  EXPECT_FLOAT_EQ(b.lights[0].specular.r, 0.25f);
}

TEST(Attenuation, DoesNotApplyToADirectionalLight) {
  Light light = directional_towards({0, -1, 0});
  light.attenuation = {0, 0, 5};
  Color c = shade_one(kOriginFacingUp, kEyeAbove, diffuse_white(), light, no_global_ambient());
  EXPECT_FLOAT_EQ(c.r, 1.0f);
}

TEST(SpotFactor, WithExponentZeroInsideTheConeIsTheUnattenuatedValue) {
  Color c = shade_one(kOriginFacingUp, kEyeAbove, diffuse_white(), spot_above(30, 0),
                      no_global_ambient());
  EXPECT_FLOAT_EQ(c.r, 1.0f);
}

TEST(SpotFactor, IsZeroOutsideTheCone) {
  Light spot = spot_above(10, 0);
  SurfacePoint p{{3, 0, 0}, {0, 1, 0}};  // 31 degrees off the axis
  auto b =
      explain_lighting(p, kEyeAbove, diffuse_white(), std::span(&spot, 1), no_global_ambient());
  EXPECT_EQ(b.lights[0].SP, 0.0f);
  EXPECT_EQ(b.color, (Color{}));
}

TEST(SpotFactor, LeavesAmbientUnderNotesAndRemovesItUnderOpenGL) {
  Material m = diffuse_white();
  m.ambient = {1, 1, 1};
  Light spot = spot_above(10, 0);
  spot.ambient = {0.3f, 0.3f, 0.3f};
  SurfacePoint outside{{3, 0, 0}, {0, 1, 0}};
  Color notes = shade_one(outside, kEyeAbove, m, spot, no_global_ambient(Profile::notes));
  Color opengl = shade_one(outside, kEyeAbove, m, spot, no_global_ambient(Profile::opengl));
  EXPECT_FLOAT_EQ(notes.r, 0.3f);
  EXPECT_EQ(opengl, (Color{}));
}

TEST(SpotFactor, FadesTowardsTheEdgeWithAPositiveExponent) {
  Light spot = spot_above(45, 8);
  float previous = 2;
  for (float x : {0.0f, 1.0f, 2.0f, 3.0f, 4.5f}) {
    Vec3 l = normalize_or_zero(spot.position - Vec3{x, 0, 0});
    float sp = spot_factor(spot, l, ConeEdge::inclusive);
    EXPECT_LT(sp, previous);
    previous = sp;
  }
  Vec3 l = normalize_or_zero(spot.position - Vec3{3, 0, 0});
  EXPECT_NEAR(spot_factor(spot, l, ConeEdge::inclusive), std::pow(5 / std::sqrt(34.0f), 8.0f),
              1e-6f);
}

TEST(SpotFactor, CutoffNinetyLightsTheHalfSpaceInFront) {
  Light spot = spot_above(90, 0);
  EXPECT_EQ(spot.cos_cutoff, 0.0f);
  EXPECT_EQ(spot_factor(spot, {0, 1, 0}, ConeEdge::inclusive), 1.0f);
  EXPECT_EQ(spot_factor(spot, {1, 0, 0}, ConeEdge::inclusive), 1.0f);  // the tie at 90
  EXPECT_EQ(spot_factor(spot, {1, 0, 0}, ConeEdge::exclusive), 0.0f);  // Mesa's strict test
  EXPECT_EQ(spot_factor(spot, normalize_or_zero(Vec3{1, -0.1f, 0}), ConeEdge::inclusive), 0.0f);
}

TEST(SpotFactor, AConeWiderThanNinetyGivesNothingBehindTheSpot) {
  // cos_phi < 0 inside a 120-degree cone: max(0, cos_phi)^c is 0, where cos_phi^c itself
  // would be positive (c = 2), negative (c = 1) or NaN (c = 1.5).
  for (float exponent : {1.0f, 2.0f, 1.5f}) {
    Light spot = spot_above(120, exponent);
    const Vec3 l = normalize_or_zero(Vec3{1, -0.3f, 0});  // cos_phi = -l.s = -0.29
    EXPECT_EQ(spot_factor(spot, l, ConeEdge::inclusive), 0.0f) << exponent;
  }
}

TEST(SpotFactor, CutoffOneEightyIsNotASpot) {
  Light spot = spot_above(180, 50);
  EXPECT_EQ(spot.cos_cutoff, -1.0f);
  EXPECT_EQ(spot_factor(spot, {0, -1, 0}, ConeEdge::inclusive), 1.0f);
}

TEST(Power, MatchesPowForWholeAndFractionalExponents) {
  for (float x : {0.0f, 1e-3f, 0.2f, 0.5f, 0.9f, 0.999f, 1.0f})
    for (float f : {0.0f, 1.0f, 2.0f, 7.0f, 32.0f, 128.0f, 255.0f, 0.5f, 12.5f, 300.0f}) {
      float expected = std::pow(x, f);
      EXPECT_NEAR(power(x, f), expected, 1e-6f + 1e-5f * expected) << x << "^" << f;
    }
  EXPECT_EQ(power(0, 0), 1.0f);
}

TEST(Specular, BlinnAndPhongAgreeAtTheMirrorDirection) {
  Material m = diffuse_white();
  m.diffuse = {0, 0, 0};
  m.specular = {1, 1, 1};
  m.shininess = 50;
  Light light = directional_towards({-1, -1, 0});
  Eye mirror{{-5, 5, 0}, normalize_or_zero(Vec3{-1, 1, 0})};
  for (auto model : {SpecularModel::blinn, SpecularModel::phong}) {
    LightingOptions o = no_global_ambient();
    o.specular = model;
    EXPECT_NEAR(shade_one(kOriginFacingUp, mirror, m, light, o).r, 1.0f, 1e-5f);
  }
}

TEST(Specular, PhongFallsFasterThanBlinnAwayFromTheMirror) {
  // r.v = cos(2 theta_h) for in-plane geometry, so for the same f Phong's lobe is narrower.
  Material m = diffuse_white();
  m.diffuse = {0, 0, 0};
  m.specular = {1, 1, 1};
  m.shininess = 10;
  Light light = directional_towards({-1, -1, 0});
  Eye off{{3, 5, 0}, {}};
  LightingOptions blinn = no_global_ambient(), phong_model = no_global_ambient();
  phong_model.specular = SpecularModel::phong;
  EXPECT_LT(shade_one(kOriginFacingUp, off, m, light, phong_model).r,
            shade_one(kOriginFacingUp, off, m, light, blinn).r);
}

TEST(Specular, BlinnPowerIsTheShownCosineToTheShininessForEvenAndOddExponents) {
  // An even whole exponent is raised from the squared cosine, without a square root; what
  // explain shows must still be cosine^f, and h.n the cosine of the unit h it shows.
  Material m = diffuse_white();
  m.specular = {1, 1, 1};
  Light point;
  point.position = {1.5f, 2, -0.7f};
  int checked = 0;
  for (float shininess : {0.0f, 2.0f, 32.0f, 128.0f, 33.0f, 7.5f, 300.0f})
    for (int step = -3; step <= 3; ++step) {
      const float x = 0.3f * float(step);
      m.shininess = shininess;
      SurfacePoint p{{x, 0, 0.3f * x}, {0.2f * x, 1, 0.1f}};
      auto b = explain_lighting(p, kEyeAbove, m, std::span(&point, 1), no_global_ambient());
      const LightContribution& c = b.lights[0];
      ASSERT_GT(c.n_dot_l, 0);
      EXPECT_NEAR(c.specular_cosine, dot(c.h_or_r, b.n), 1e-6f);
      float expected = std::pow(c.specular_cosine, shininess);
      EXPECT_NEAR(c.specular_power, expected, 1e-6f + 1e-5f * expected) << shininess << " " << x;
      EXPECT_GT(c.specular_power, 0);
      ++checked;
    }
  EXPECT_EQ(checked, 7 * 7);
}

TEST(Specular, IsZeroWhereTheLightIsBehindTheSurface) {
  Material m = diffuse_white();
  m.specular = {1, 1, 1};
  m.shininess = 0;  // (h.n)^0 = 1 would light everything if the l.n test were missing
  Light light = directional_towards({0, 1, 0});
  Eye below{{0, -10, 0}, {}};
  auto b = explain_lighting(kOriginFacingUp, below, m, std::span(&light, 1), no_global_ambient());
  EXPECT_EQ(b.lights[0].specular, (Color{}));
}

TEST(Specular, ShininessZeroGivesTheFullSpecularWhereLit) {
  Material m = diffuse_white();
  m.diffuse = {0, 0, 0};
  m.specular = {0.5f, 0.5f, 0.5f};
  m.shininess = 0;
  Light light = directional_towards({-1, -1, 0});
  Eye side{{-5, 1, 0}, {}};
  EXPECT_FLOAT_EQ(shade_one(kOriginFacingUp, side, m, light, no_global_ambient()).r, 0.5f);
}

TEST(Fresnel, SchlickIsRhoSAtNormalIncidenceAndOneAtGrazing) {
  Material m = diffuse_white();
  m.specular = {0.04f, 0.04f, 0.04f};
  LightingOptions o = no_global_ambient();
  o.fresnel = Fresnel::schlick;
  Light overhead = directional_towards({0, -1, 0});
  auto b = explain_lighting(kOriginFacingUp, kEyeAbove, m, std::span(&overhead, 1), o);
  EXPECT_FLOAT_EQ(b.lights[0].beta, 0.0f);
  EXPECT_FLOAT_EQ(b.lights[0].rho_s_effective.r, 0.04f);
  Light grazing = directional_towards({-1, -1e-4f, 0});
  b = explain_lighting(kOriginFacingUp, kEyeAbove, m, std::span(&grazing, 1), o);
  EXPECT_NEAR(b.lights[0].beta, 1.0f, 1e-3f);
  EXPECT_NEAR(b.lights[0].rho_s_effective.r, 1.0f, 1e-3f);
}

TEST(Fresnel, SchlickViewUsesTheViewCosine) {
  Material m = diffuse_white();
  m.specular = {0.04f, 0.04f, 0.04f};
  LightingOptions o = no_global_ambient();
  o.fresnel = Fresnel::schlick_view;
  Light overhead = directional_towards({0, -1, 0});
  Eye grazing{{10, 0.001f, 0}, {}};
  auto b = explain_lighting(kOriginFacingUp, grazing, m, std::span(&overhead, 1), o);
  EXPECT_NEAR(b.lights[0].beta, 1.0f, 1e-3f);
}

TEST(EdgeCases, ALightAtTheShadedPointGivesAFiniteResult) {
  Light light;
  light.position = kOriginFacingUp.position;
  light.attenuation = {0, 1, 0};  // 1/(kl d) is infinite at d = 0 without the floor
  Material m = diffuse_white();
  m.specular = {1, 1, 1};
  auto b =
      explain_lighting(kOriginFacingUp, kEyeAbove, m, std::span(&light, 1), no_global_ambient());
  EXPECT_TRUE(all_finite(b.unclamped));
  EXPECT_EQ(b.lights[0].l, kOriginFacingUp.normal);
  EXPECT_FLOAT_EQ(b.lights[0].S, 1 / kMinAttenuationDenominator);
  EXPECT_EQ(finish_color(b.unclamped, profile_options(Profile::notes)), (Color{1, 1, 1}));
}

TEST(EdgeCases, AZeroNormalGetsOnlyEmissiveAndAmbient) {
  Material m = diffuse_white();
  m.ambient = {1, 1, 1};
  m.specular = {1, 1, 1};
  m.emissive = {0.1f, 0, 0};
  Light light = directional_towards({0, -1, 0});
  light.ambient = {0.2f, 0.2f, 0.2f};
  SurfacePoint p{{0, 0, 0}, {0, 0, 0}};
  Color c = shade_one(p, kEyeAbove, m, light, no_global_ambient());
  EXPECT_TRUE(all_finite(c));
  EXPECT_FLOAT_EQ(c.r, 0.3f);
  EXPECT_FLOAT_EQ(c.g, 0.2f);
}

TEST(EdgeCases, LightOppositeTheViewerHasNoBlinnHalfVector) {
  Material m = diffuse_white();
  m.specular = {1, 1, 1};
  m.shininess = 0;
  Light light;
  light.position = {0, 1, 0};
  Eye below{{0, -1, 0}, {}};
  SurfacePoint p{{0, 0, 0}, {0, 1, 0}};
  Color c = shade_one(p, below, m, light, no_global_ambient());
  EXPECT_TRUE(all_finite(c));
}

TEST(Clamp, UnitClampsAndNoneKeepsTheSum) {
  Material m = diffuse_white();
  Light a = directional_towards({0, -1, 0}), b = a;
  Light both[] = {a, b};
  LightingOptions o = no_global_ambient();
  EXPECT_FLOAT_EQ(evaluate_lighting(kOriginFacingUp, kEyeAbove, m, both, o).r, 2.0f);
  o.clamp = ColorClamp::unit;
  EXPECT_FLOAT_EQ(evaluate_lighting(kOriginFacingUp, kEyeAbove, m, both, o).r, 1.0f);
}

TEST(TwoSided, LightsABackFaceWithTheFlippedNormal) {
  Light below = directional_towards({0, 1, 0});
  SurfacePoint back{{0, 0, 0}, {0, 1, 0}, Facing::back};
  LightingOptions o = no_global_ambient();
  EXPECT_EQ(shade_one(back, kEyeAbove, diffuse_white(), below, o), (Color{}));
  o.sides = Sides::two;
  EXPECT_FLOAT_EQ(shade_one(back, kEyeAbove, diffuse_white(), below, o).r, 1.0f);
}

TEST(Viewer, InfiniteUsesTheConstantDirection) {
  Material m = diffuse_white();
  m.diffuse = {0, 0, 0};
  m.specular = {1, 1, 1};
  m.shininess = 100;
  Light light = directional_towards({0, -1, 0});
  // The eye position is far off the mirror direction, the infinite view direction is on it.
  Eye eye{{50, 1, 0}, {0, 1, 0}};
  LightingOptions o = no_global_ambient();
  EXPECT_LT(shade_one(kOriginFacingUp, eye, m, light, o).r, 0.01f);
  o.viewer = ViewerModel::infinite;
  EXPECT_FLOAT_EQ(shade_one(kOriginFacingUp, eye, m, light, o).r, 1.0f);
}

TEST(Explain, SumsToTheSameColourAsEvaluate) {
  Material m;
  m.specular = {0.5f, 0.4f, 0.3f};
  m.shininess = 20;
  m.emissive = {0.01f, 0.02f, 0.03f};
  Light lights[3] = {directional_towards({-1, -2, -0.5f}), Light{}, spot_above(30, 4)};
  lights[1].position = {1, 2, 3};
  lights[1].attenuation = {1, 0.1f, 0.01f};
  lights[1].ambient = {0.1f, 0.1f, 0.1f};
  SurfacePoint p{{0.2f, 0, 0.1f}, {0.1f, 1, 0.2f}};
  Eye eye{{0, 3, 4}, {0, 0, 1}};
  for (Profile profile : {Profile::notes, Profile::opengl, Profile::mesa}) {
    LightingOptions o = profile_options(profile);
    auto b = explain_lighting(p, eye, m, lights, o);
    EXPECT_EQ(b.color, evaluate_lighting(p, eye, m, lights, o));
    Color sum = b.emissive + b.global_ambient;
    for (const auto& c : b.lights) sum += c.ambient + c.diffuse + c.specular;
    EXPECT_EQ(sum, b.unclamped);
  }
}

TEST(Profiles, DifferOnlyInTheirDocumentedRules) {
  LightingOptions notes = profile_options(Profile::notes);
  LightingOptions opengl = profile_options(Profile::opengl);
  LightingOptions mesa = profile_options(Profile::mesa);
  EXPECT_EQ(notes.spot_on_ambient, SpotOnAmbient::no);
  EXPECT_EQ(opengl.spot_on_ambient, SpotOnAmbient::yes);
  EXPECT_EQ(notes.viewer, ViewerModel::local);
  EXPECT_EQ(opengl.viewer, ViewerModel::infinite);
  EXPECT_EQ(opengl.cone_edge, ConeEdge::inclusive);
  EXPECT_EQ(mesa.cone_edge, ConeEdge::exclusive);
  EXPECT_EQ(opengl.global_ambient, (Color{0.2f, 0.2f, 0.2f}));
}

TEST(LightProblems, RejectsAllZeroAttenuationAndNonUnitDirections) {
  Light light;
  light.attenuation = {0, 0, 0};
  EXPECT_TRUE(find_light_problem(light).has_value());
  light.attenuation = {0, 0, 1};
  EXPECT_FALSE(find_light_problem(light).has_value());
  Light spot = spot_above(20, 1);
  spot.direction = {0, -2, 0};
  EXPECT_TRUE(find_light_problem(spot).has_value());
}

}  // namespace
}  // namespace phong
