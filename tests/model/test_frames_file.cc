// Frames YAML files: frames on bodies, merged links and other frames; errors name the file,
// line and field.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "core/model/urdf_loader.h"

namespace wbp {
namespace {

const std::string kUrdf = std::string(WBP_SOURCE_DIR) + "/tests/model/data/merged_links.urdf";

class FramesFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    UrdfLoadOptions options;
    options.load_frames_file = false;
    std::vector<std::string> warnings;
    model_ = LoadUrdfModel(kUrdf, options, &warnings);
    path_ = (std::filesystem::temp_directory_path() /
             ("wbp_frames_" + std::to_string(::getpid()) + ".yaml"))
                .string();
  }
  void TearDown() override { std::filesystem::remove(path_); }

  // Writes `text` to the temporary file and returns the error of loading it ("" if none).
  std::string LoadError(const std::string& text) {
    std::ofstream(path_) << text;
    try {
      LoadFramesFile(path_, model_);
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    return "";
  }

  void ExpectError(const std::string& text, const std::string& line_and_field,
                   const std::string& what) {
    const std::string message = LoadError(text);
    EXPECT_EQ(message.rfind(path_ + ":" + line_and_field, 0), 0u) << message;
    EXPECT_NE(message.find(what), std::string::npos) << message;
  }

  Model model_;
  std::string path_;
};

TEST_F(FramesFileTest, AddsFrames) {
  ASSERT_EQ(LoadError("frames:\n"
                      "  - name: foot\n"
                      "    parent: carriage\n"
                      "    xyz: [0, 0, -0.1]\n"
                      "  - name: on_sensor\n"
                      "    parent: sensor\n"
                      "    xyz: [1, 0, 0]\n"
                      "    rpy: [0, 0, 0.5]\n"),
            "");
  const Frame& foot = model_.frames[model_.GetFrame("foot")];
  EXPECT_EQ(foot.kind, Frame::Kind::kUser);
  EXPECT_EQ(model_.bodies[foot.body].name, "carriage");
  EXPECT_TRUE(foot.X_BF.translation().isApprox(Eigen::Vector3d(0, 0, -0.1)));
  // sensor is rotated 90 deg about z at (0, 0.2, 0) in base: its x axis is base's y.
  const Frame& on_sensor = model_.frames[model_.GetFrame("on_sensor")];
  EXPECT_EQ(on_sensor.body, 0);
  EXPECT_TRUE(on_sensor.X_BF.translation().isApprox(Eigen::Vector3d(0, 1.2, 0), 1e-12));
  EXPECT_TRUE(on_sensor.X_BF.linear().isApprox(
      Eigen::AngleAxisd(M_PI / 2 + 0.5, Eigen::Vector3d::UnitZ()).toRotationMatrix(), 1e-12));
}

TEST_F(FramesFileTest, EmptyListIsFine) { EXPECT_EQ(LoadError("frames:\n"), ""); }

TEST_F(FramesFileTest, Errors) {
  ExpectError("frames:\n  - name: a\n    parent: nowhere\n", "3: frames[0].parent",
              "no frame or body named 'nowhere'");
  ExpectError("frames:\n  - parent: base\n", "2: frames[0].name", "missing");
  ExpectError("frames:\n  - name: a\n    parent: base\n    xyz: [1, 2]\n", "4: frames[0].xyz",
              "3 numbers");
  ExpectError("frames:\n  - name: a\n    parent: base\n    rpy: [1, x, 2]\n", "4: frames[0].rpy[1]",
              "not a number");
  ExpectError("frames:\n  - name: a\n    parent: base\n    xyz: [1, .nan, 2]\n",
              "4: frames[0].xyz[1]", "finite");
  ExpectError("frames:\n  - name: base\n    parent: base\n", "2: frames[0].name",
              "already a body or frame");
  ExpectError("frames:\n  - name: a\n    parent: base\n    xzy: [0, 0, 0]\n", "4: frames[0].xzy",
              "unknown field");
  ExpectError("robot_frames: []\n", "1: frames", "missing");
  ExpectError("frames: [a, {b: 1\n", "", "malformed YAML");
}

TEST_F(FramesFileTest, MissingFile) {
  try {
    LoadFramesFile("/nonexistent/f.yaml", model_);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/f.yaml"), std::string::npos);
  }
}

TEST_F(FramesFileTest, ExplicitFramesFileOptionIsRead) {
  std::ofstream(path_) << "frames:\n  - name: extra\n    parent: hand\n";
  UrdfLoadOptions options;
  options.frames_file = path_;
  std::vector<std::string> warnings;
  const Model model = LoadUrdfModel(kUrdf, options, &warnings);
  EXPECT_TRUE(model.FindFrame("extra").has_value());
  EXPECT_FALSE(model.FindFrame("tool_tip").has_value());  // the default file is not read
}

}  // namespace
}  // namespace wbp
