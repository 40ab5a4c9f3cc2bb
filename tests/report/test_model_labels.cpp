// model_labels: shared leading directories dropped, nothing else; distinct names stay distinct.
#include <gtest/gtest.h>

#include <random>
#include <set>

#include "report/dissimilarity_map.h"
#include "report/model_labels.h"

namespace vp {
namespace {

TEST(ModelLabels, DropTheDirectoriesEveryNameShares) {
  EXPECT_EQ(model_labels({"data/furniture/chair/a.obj", "data/furniture/table/b.obj"}),
            (std::vector<std::string>{"chair/a.obj", "table/b.obj"}));
  EXPECT_EQ(model_labels({"/m/cup1.off", "/m/cup2.off"}),
            (std::vector<std::string>{"cup1.off", "cup2.off"}));  // never part of a file name
  EXPECT_EQ(model_labels({"x/a/b.obj"}), (std::vector<std::string>{"b.obj"}));
  EXPECT_EQ(model_labels({"a/b", "a/b/c"}), (std::vector<std::string>{"b", "b/c"}));
  EXPECT_EQ(model_labels({"cup", "fish"}), (std::vector<std::string>{"cup", "fish"}));
  EXPECT_EQ(model_labels({"a/", "a/x"}), (std::vector<std::string>{"a/", "a/x"}));
  EXPECT_TRUE(model_labels({}).empty());
}

TEST(ModelLabels, EachLabelIsItsNameAfterOneSharedCut) {
  std::mt19937 rng(11);
  const char* parts[] = {"a", "b", "ab", "data", "x.obj", "y.off", ""};
  for (int trial = 0; trial < 500; ++trial) {
    std::vector<std::string> names(1 + rng() % 5);
    for (auto& name : names) {
      const int depth = 1 + static_cast<int>(rng() % 4);
      for (int k = 0; k < depth; ++k) name += std::string(k ? "/" : "") + parts[rng() % 7];
    }
    const auto labels = model_labels(names);
    ASSERT_EQ(labels.size(), names.size());
    const std::size_t cut = names[0].size() - labels[0].size();
    for (std::size_t i = 0; i < names.size(); ++i) {
      // The same number of leading characters dropped from every name, ending at a '/'.
      ASSERT_EQ(names[i].size() - labels[i].size(), cut) << names[i];
      EXPECT_EQ(names[i].substr(cut), labels[i]);
      if (cut > 0) {
        EXPECT_EQ(names[i][cut - 1], '/');
        EXPECT_EQ(names[i].substr(0, cut), names[0].substr(0, cut));
      }
      if (!names[i].empty()) {
        EXPECT_FALSE(labels[i].empty());
      }
    }
    EXPECT_EQ(std::set<std::string>(labels.begin(), labels.end()).size(),
              std::set<std::string>(names.begin(), names.end()).size());
  }
}

TEST(ModelLabels, MapsDrawTheShortLabelsAndKeepFullNamesInCellTitles) {
  const DistanceMatrix d = {{0, 1, 2}, {1, 0, 3}, {2, 3, 0}};
  const std::vector<std::string> paths{"runs/set/cup.obj", "runs/set/fish.obj",
                                       "runs/set/vase.obj"};
  EXPECT_EQ(dissimilarity_map_image(paths, d, "VMI", 20).image.rgb,
            dissimilarity_map_image({"cup.obj", "fish.obj", "vase.obj"}, d, "VMI", 20).image.rgb);
  const std::string svg = dissimilarity_map_svg(paths, d, "VMI");
  EXPECT_NE(svg.find(">cup.obj</text>"), std::string::npos);
  EXPECT_EQ(svg.find(">runs/set/cup.obj</text>"), std::string::npos);
  EXPECT_NE(svg.find("runs/set/cup.obj"), std::string::npos);  // in the cells' titles
}

}  // namespace
}  // namespace vp
