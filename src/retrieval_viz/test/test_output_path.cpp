// Snapshots go inside the output folder and nowhere else.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "retrieval_viz/output_path.h"

using retrieval_viz::resolveOutputPath;
namespace fs = std::filesystem;

namespace {

struct Folders {
  fs::path base = fs::temp_directory_path() / ("retrieval_viz_test_paths_" + std::to_string(getpid()));
  fs::path out = base / "out", elsewhere = base / "elsewhere";
  Folders() {
    fs::remove_all(base);
    fs::create_directories(out);
    fs::create_directories(elsewhere);
  }
  ~Folders() { fs::remove_all(base); }
};

std::string refusal(const std::string& root, const std::string& requested) {
  std::string resolved, error;
  return resolveOutputPath(root, requested, &resolved, &error) ? "" : error;
}

}  // namespace

TEST(OutputPath, PathsInsideTheFolderResolveAndTheirFoldersAreMade) {
  Folders f;
  std::string resolved, error;
  ASSERT_TRUE(resolveOutputPath(f.out.string(), "a.png", &resolved, &error)) << error;
  EXPECT_EQ(resolved, (fs::canonical(f.out) / "a.png").string());
  ASSERT_TRUE(resolveOutputPath(f.out.string(), "goal_001/02_after_ias.png", &resolved, &error)) << error;
  EXPECT_TRUE(fs::is_directory(f.out / "goal_001"));
  ASSERT_TRUE(resolveOutputPath(f.out.string() + "/", (f.out / "x" / ".." / "b.PNG").string(), &resolved, &error))
      << error;
  EXPECT_EQ(resolved, (fs::canonical(f.out) / "b.PNG").string());
  // The folder itself is made when it is missing.
  ASSERT_TRUE(resolveOutputPath((f.base / "new").string(), "c.png", &resolved, &error)) << error;
}

TEST(OutputPath, EverythingElseIsRefusedWithAReason) {
  Folders f;
  const std::string root = f.out.string();
  EXPECT_NE(refusal(root, ""), "");
  EXPECT_NE(refusal(root, "picture.jpg").find(".png"), std::string::npos);
  EXPECT_NE(refusal(root, "folder/"), "");
  EXPECT_NE(refusal(root, "../escape.png").find("outside"), std::string::npos);
  EXPECT_NE(refusal(root, "a/../../escape.png").find("outside"), std::string::npos);
  EXPECT_NE(refusal(root, (f.elsewhere / "x.png").string()).find("outside"), std::string::npos);
  EXPECT_NE(refusal(root, "/etc/passwd.png").find("outside"), std::string::npos);
  fs::create_symlink(f.elsewhere, f.out / "link");
  EXPECT_NE(refusal(root, "link/x.png").find("link"), std::string::npos);
  EXPECT_NE(refusal(root, "link/deeper/x.png"), "");
  EXPECT_FALSE(fs::exists(f.elsewhere / "deeper"));  // nothing made outside
  fs::create_directories(f.out / "dir.png");
  EXPECT_NE(refusal(root, "dir.png"), "");
  fs::create_symlink(f.elsewhere / "target.png", f.out / "file_link.png");
  EXPECT_NE(refusal(root, "file_link.png"), "");
  EXPECT_FALSE(fs::exists(f.elsewhere / "x.png"));
}
