// `uam figure`: every figure is drawn (PNG and SVG) with a caption, and a bad name is an error.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "experiments/figures.hpp"

namespace uam {
namespace {

TEST(Figures, EveryFigureIsWrittenWithItsCaption) {
  FigureOptions o;
  o.out_dir = ::testing::TempDir() + "/uam-figures-test";
  std::filesystem::remove_all(o.out_dir);
  std::ostringstream out, err;
  ASSERT_EQ(run_figures(o, out, err), 0) << err.str();
  std::ifstream in(o.out_dir + "/figures.json");
  const auto doc = nlohmann::json::parse(in);
  ASSERT_EQ(doc.size(), figure_list().size());
  for (const auto& f : doc) {
    for (const auto& file : f["files"]) {
      const auto path = o.out_dir + "/" + file.get<std::string>();
      ASSERT_TRUE(std::filesystem::exists(path)) << path;
      EXPECT_GT(std::filesystem::file_size(path), 1000u) << path;
    }
    EXPECT_FALSE(f["caption"].empty()) << f["figure"];
  }
  // The PNG signature, and no temporary file left behind.
  std::ifstream png(o.out_dir + "/fig-3.16-uam-flips.png", std::ios::binary);
  char sig[8];
  png.read(sig, 8);
  EXPECT_EQ(std::string(sig + 1, 3), "PNG");
  for (const auto& e : std::filesystem::directory_iterator(o.out_dir))
    EXPECT_EQ(e.path().extension(), e.path().extension() == ".json"  ? ".json"
                                    : e.path().extension() == ".svg" ? ".svg"
                                                                     : ".png");
}

TEST(Figures, UnknownFigureIsAnError) {
  FigureOptions o;
  o.only = {"fig-9.9"};
  std::ostringstream out, err;
  EXPECT_EQ(run_figures(o, out, err), 2);
  EXPECT_NE(err.str().find("unknown figure"), std::string::npos);
}

}  // namespace
}  // namespace uam
