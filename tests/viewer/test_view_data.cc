// The view data and page of `wbp view`: samples hit the knots exactly, the scene and contacts
// come from the plan, the robot from its visual model (else its collision shapes), and the page
// is one file with three.js inlined and no external reference.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cstring>
#include <regex>

#include "core/kinematics/kinematics.h"
#include "core/kinematics/kinematics_data.h"
#include "core/model/urdf_visuals.h"
#include "planning/plan_check.h"
#include "tests/planning/synthetic_plans.h"
#include "viewer/base64.h"
#include "viewer/view_data.h"
#include "viewer/view_page.h"

namespace wbp::viewer {
namespace {

using wbp::testing::FlyingHumanoid;
using wbp::testing::SyntheticPlan;

std::vector<float> Floats(const std::string& base64) {
  static const std::string kAlphabet =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::vector<unsigned char> bytes;
  unsigned buffer = 0;
  int bits = 0;
  for (char c : base64) {
    if (c == '=') break;
    buffer = (buffer << 6) | static_cast<unsigned>(kAlphabet.find(c));
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      bytes.push_back(static_cast<unsigned char>((buffer >> bits) & 0xff));
    }
  }
  std::vector<float> out(bytes.size() / sizeof(float));
  std::memcpy(out.data(), bytes.data(), out.size() * sizeof(float));
  return out;
}

TEST(Base64, KnownValues) {
  EXPECT_EQ(Base64("", 0), "");
  EXPECT_EQ(Base64("f", 1), "Zg==");
  EXPECT_EQ(Base64("fo", 2), "Zm8=");
  EXPECT_EQ(Base64("foo", 3), "Zm9v");
  EXPECT_EQ(Base64("foobar", 6), "Zm9vYmFy");
}

TEST(ViewData, PlanSamplesSceneContactsAndResiduals) {
  const SyntheticPlan s = FlyingHumanoid();
  const Model& model = *s.model;
  std::vector<std::string> warnings;
  const VisualModel visuals =
      LoadUrdfVisualModel(model, wbp::testing::HumanoidUrdf(), {}, &warnings);
  ASSERT_FALSE(visuals.empty());
  const PlanCheckReport report = CheckPlan(s.plan, model);
  ViewDataOptions options;
  options.samples_per_interval = 4;
  RobotGeometryStatistics stats;
  const nlohmann::json data =
      PlanViewData(model, visuals, s.plan, &report, options, &stats, warnings);
  EXPECT_TRUE(warnings.empty()) << ::testing::PrintToString(warnings);
  EXPECT_EQ(data["kind"], "plan");
  EXPECT_EQ(data["geometry"]["source"], "visual");
  EXPECT_TRUE(stats.visual);
  EXPECT_EQ(stats.shapes, static_cast<int>(visuals.geometries.size()));

  // Samples: 4 per interval, sample 4 k at knot k, where the poses are the knot's own.
  const int N = s.plan.num_knots();
  const auto& t = data["samples"]["t"];
  ASSERT_EQ(static_cast<int>(t.size()), 4 * (N - 1) + 1);
  const std::vector<float> poses = Floats(data["samples"]["poses"].get<std::string>());
  const std::vector<float> com = Floats(data["samples"]["com"].get<std::string>());
  const int nb = model.num_bodies();
  ASSERT_EQ(poses.size(), t.size() * nb * 7);
  ASSERT_EQ(com.size(), t.size() * 3);
  KinematicsData kin(model);
  for (int k = 0; k < N; ++k) {
    EXPECT_DOUBLE_EQ(t[4 * k].get<double>(), s.plan.knots[k].t);
    ForwardKinematics(model, kin, s.plan.knots[k].q);
    CenterOfMass(model, kin);
    for (int b = 0; b < nb; ++b) {
      const float* p = &poses[(4 * k * nb + b) * 7];
      EXPECT_TRUE(Eigen::Vector3f(p[0], p[1], p[2])
                      .isApprox(kin.X_WB[b].translation().cast<float>(), 1e-5f));
      const Eigen::Quaterniond r(kin.X_WB[b].linear());
      EXPECT_NEAR(std::abs(Eigen::Vector4d(p[3], p[4], p[5], p[6]).dot(r.coeffs())), 1.0, 1e-5);
    }
    EXPECT_TRUE(Eigen::Vector3f(com[12 * k], com[12 * k + 1], com[12 * k + 2])
                    .isApprox(kin.p_WCm.cast<float>(), 1e-5f));
  }
  // The scene: the soles' bounded plane and the bar, once each.
  const auto& surfaces = data["scene"]["surfaces"];
  int planes = 0, bars = 0;
  for (const auto& surface : surfaces) {
    if (surface["type"] == "plane") ++planes;
    if (surface["type"] == "bar") ++bars;
  }
  EXPECT_EQ(planes, 1);
  EXPECT_EQ(bars, 1);
  ASSERT_EQ(data["contacts"].size(), s.plan.contacts.size());
  for (std::size_t j = 0; j < s.plan.contacts.size(); ++j) {
    EXPECT_EQ(data["contacts"][j]["name"], s.plan.contacts[j].name);
    EXPECT_EQ(static_cast<int>(data["contacts"][j]["active"].size()), N);
  }
  ASSERT_EQ(static_cast<int>(data["knots"]["residual"].size()), N);
  for (int k = 0; k < N; ++k) {
    EXPECT_DOUBLE_EQ(data["knots"]["residual"][k].get<double>(), report.knot_worst[k]);
  }
  EXPECT_EQ(data["check"]["ok"], report.ok());
}

TEST(ViewData, CollisionShapesWithoutAVisualModelAndPostures) {
  const SyntheticPlan s = FlyingHumanoid();
  std::vector<std::string> warnings;
  RobotGeometryStatistics stats;
  const nlohmann::json data = PostureViewData(
      *s.model, VisualModel{}, {s.plan.knots[0].q, s.plan.knots[1].q}, {}, &stats, warnings);
  EXPECT_EQ(data["kind"], "posture");
  EXPECT_EQ(data["geometry"]["source"], "collision");
  EXPECT_FALSE(stats.visual);
  int collisions = 0;
  for (const Body& body : s.model->bodies) collisions += static_cast<int>(body.collisions.size());
  EXPECT_EQ(stats.shapes, collisions);
  EXPECT_EQ(data["samples"]["t"].size(), 2u);
  EXPECT_THROW(PostureViewData(*s.model, VisualModel{}, {Eigen::VectorXd(3)}, {}, &stats, warnings),
               std::invalid_argument);
}

TEST(ViewPage, OneFileWithThreeJsInlinedAndNoExternalReference) {
  const SyntheticPlan s = FlyingHumanoid();
  std::vector<std::string> warnings;
  nlohmann::json data =
      PostureViewData(*s.model, VisualModel{}, {s.plan.knots[0].q}, {}, nullptr, warnings);
  data["title"] = "a title with </script> inside";
  const std::string page = ViewPageHtml(data, DefaultThreeJsDir());
  // three.js r111 and OrbitControls are inside; the data cannot close its script element.
  EXPECT_NE(page.find("REVISION=\"111\""), std::string::npos);
  EXPECT_NE(page.find("OrbitControls"), std::string::npos);
  EXPECT_NE(page.find("a title with <\\/script> inside"), std::string::npos);
  // Four script elements, none with a src, no stylesheet or image fetched from anywhere.
  const std::regex open("<script[ >]");
  EXPECT_EQ(
      std::distance(std::sregex_iterator(page.begin(), page.end(), open), std::sregex_iterator()),
      4);
  const std::regex close("</script>");
  EXPECT_EQ(
      std::distance(std::sregex_iterator(page.begin(), page.end(), close), std::sregex_iterator()),
      4);
  EXPECT_EQ(page.find("<script src"), std::string::npos);
  EXPECT_EQ(page.find("<link"), std::string::npos);
  EXPECT_EQ(page.find("import("), std::string::npos);
  EXPECT_THROW(ViewPageHtml(data, "/nonexistent"), std::runtime_error);
}

}  // namespace
}  // namespace wbp::viewer
