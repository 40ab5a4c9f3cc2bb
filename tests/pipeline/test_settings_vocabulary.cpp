// The shared settings vocabulary: every setting parses what its range says and refuses the rest
// with a reason naming the option, the combinations are checked together, and the help lines
// print the table's limits.
#include <gtest/gtest.h>

#include <string>

#include "common/error.h"
#include "pipeline/settings_vocabulary.h"
#include "sphere/viewpoint_sphere.h"

namespace vp {
namespace {

std::string refusal(const char* name, const char* value) {
  AnalysisSettings settings;
  try {
    apply_setting(settings, name, value);
    finish_settings(settings);
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::invalid_argument);
    return e.what();
  }
  return "";
}

TEST(SettingsVocabulary, AcceptsEveryValueOfItsRange) {
  AnalysisSettings s;
  for (int level = 0; level <= setting_limits::max_sphere_level; ++level) {
    const auto n = std::to_string(viewpoint_count_for_level(level));
    apply_setting(s, "viewpoints", n);
    EXPECT_EQ(s.channel.viewpoints, viewpoint_count_for_level(level));
  }
  apply_setting(s, "resolution", "8x8192");
  EXPECT_EQ(s.channel.visibility.width, 8);
  EXPECT_EQ(s.channel.visibility.height, 8192);
  apply_setting(s, "estimator", "object");
  EXPECT_EQ(s.channel.visibility.estimator, Estimator::object);
  apply_setting(s, "samples", "4096");
  EXPECT_EQ(s.channel.visibility.object_samples, 4096);
  apply_setting(s, "max-triangles", "12");
  EXPECT_EQ(s.load.max_triangles, 12u);
  apply_setting(s, "rotation", "shared");
  EXPECT_TRUE(s.similarity.shared_rotation);
  apply_setting(s, "viewpoints", "642");
  apply_setting(s, "bands", "16");
  finish_settings(s);
  EXPECT_EQ(s.similarity.bands, 16);
  EXPECT_EQ(s.given.count("bands"), 1u);
}

TEST(SettingsVocabulary, RefusesWhatIsOutOfRangeNamingTheOption) {
  EXPECT_EQ(refusal("viewpoints", "10242"), "--viewpoints '10242': must be within 12..2562");
  EXPECT_EQ(refusal("viewpoints", "100"), "--viewpoints '100': must be 12, 42, 162, 642 or 2562");
  EXPECT_EQ(refusal("resolution", "8193x8"), "--resolution '8193': must be within 8..8192");
  EXPECT_EQ(refusal("resolution", "640"), "--resolution '640': expected WxH, e.g. 640x480");
  EXPECT_EQ(refusal("samples", "x"), "--samples 'x': not an integer");
  EXPECT_EQ(refusal("estimator", "pixels"), "--estimator 'pixels': must be image or object");
  EXPECT_EQ(refusal("alpha", "1.5"), "--alpha '1.5': out of range");
  EXPECT_EQ(refusal("bands", "17"), "--bands 17: at most 16 at 642 viewpoints ((L+1)^2 <= N/2)");
  EXPECT_NE(refusal("weights", "foo:1").find("--weights 'foo:1': unknown sphere"),
            std::string::npos);
  AnalysisSettings s;
  EXPECT_THROW(apply_setting(s, "frobnicate", "1"), Error);
}

TEST(SettingsVocabulary, ChecksCombinationsTogether) {
  AnalysisSettings both;
  apply_setting(both, "alpha", "0.5");
  apply_setting(both, "weights", "vmi:1");
  EXPECT_THROW(finish_settings(both), Error);
  AnalysisSettings thesis_bands;
  apply_setting(thesis_bands, "search", "thesis");
  apply_setting(thesis_bands, "bands", "4");
  EXPECT_THROW(finish_settings(thesis_bands), Error);
  AnalysisSettings so3_step;
  apply_setting(so3_step, "step", "10");
  EXPECT_THROW(finish_settings(so3_step), Error);
  AnalysisSettings small_sphere;  // 12 viewpoints determine bands up to 1
  apply_setting(small_sphere, "viewpoints", "12");
  apply_setting(small_sphere, "bands", "2");
  EXPECT_THROW(finish_settings(small_sphere), Error);
}

TEST(SettingsVocabulary, HelpPrintsTheTablesLimits) {
  const SettingSpec* viewpoints = find_setting("viewpoints");
  ASSERT_NE(viewpoints, nullptr);
  EXPECT_EQ(setting_range(*viewpoints), "12, 42, 162, 642 or 2562 (default 642)");
  const SettingSpec* resolution = find_setting("resolution");
  ASSERT_NE(resolution, nullptr);
  EXPECT_EQ(setting_help(*resolution),
            "--resolution WxH: image estimator resolution; sides 8..8192 (default 640x480)");
  EXPECT_EQ(find_setting("nothing"), nullptr);
  for (const SettingSpec& spec : shared_settings()) {
    EXPECT_TRUE(setting_help(spec).starts_with(std::string("--") + spec.name)) << spec.name;
  }
}

}  // namespace
}  // namespace vp
