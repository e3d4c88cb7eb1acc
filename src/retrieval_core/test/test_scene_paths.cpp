// Scene files named by a request from outside are read and written only inside the scene folders.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "retrieval_core/scene_file.h"
#include "retrieval_core/scene_paths.h"

using namespace retrieval_core;
namespace fs = std::filesystem;

namespace {

// root/ok.yaml, root/sub/x.yaml, root/notes.txt, root/dir.yaml/ (a folder), root/big.yaml (too big),
// root/link.yaml -> outside/evil.yaml, outside/evil.yaml; all in a fresh temporary folder.
class ScenePaths : public ::testing::Test {
 protected:
  void SetUp() override {
    char name[] = "/tmp/scene_paths_XXXXXX";
    ASSERT_NE(mkdtemp(name), nullptr);
    base_ = fs::canonical(name);
    root_ = base_ / "root";
    fs::create_directories(root_ / "sub");
    fs::create_directories(root_ / "dir.yaml");
    fs::create_directories(base_ / "outside");
    for (const fs::path& f :
         {root_ / "ok.yaml", root_ / "sub" / "x.yaml", root_ / "notes.txt", base_ / "outside" / "evil.yaml"})
      std::ofstream(f) << "name: x\n";
    std::ofstream(root_ / "big.yaml") << std::string(kMaxSceneFileBytes + 1, '#');
    fs::create_symlink(base_ / "outside" / "evil.yaml", root_ / "link.yaml");
    roots_ = {root_.string()};
  }
  void TearDown() override { fs::remove_all(base_); }

  std::string refusal(const std::string& path, bool save = false) {
    try {
      save ? resolveSceneSavePath(path, roots_) : resolveScenePath(path, roots_);
    } catch (const SceneError& e) {
      return e.what();
    }
    return "";
  }

  fs::path base_, root_;
  std::vector<std::string> roots_;
};

}  // namespace

TEST_F(ScenePaths, FilesInsideTheRootsResolveToTheirRealPath) {
  EXPECT_EQ(resolveScenePath("ok.yaml", roots_), (root_ / "ok.yaml").string());
  EXPECT_EQ(resolveScenePath((root_ / "ok.yaml").string(), roots_), (root_ / "ok.yaml").string());
  EXPECT_EQ(resolveScenePath("sub/../sub/x.yaml", roots_), (root_ / "sub" / "x.yaml").string());
  // A second root is searched when the first has no such file.
  roots_ = {(root_ / "sub").string(), root_.string()};
  EXPECT_EQ(resolveScenePath("ok.yaml", roots_), (root_ / "ok.yaml").string());
}

TEST_F(ScenePaths, EverythingElseIsRefusedWithTheReason) {
  const struct {
    std::string path, expected;
  } cases[] = {
      {"", "no scene file named"},
      {std::string("ok.yaml\0../x", 12), "NUL byte"},
      {"notes.txt", "must end in .yaml or .yml"},
      {"../outside/evil.yaml", "outside the scene folders"},
      {(base_ / "outside" / "evil.yaml").string(), "outside the scene folders"},
      {(root_ / ".." / "outside" / "evil.yaml").string(), "outside the scene folders"},
      {(root_ / "link.yaml").string(), "outside the scene folders"},  // a symlink out of the root
      {"missing.yaml", "no such scene file"},
      {"dir.yaml", "not a regular file"},
      {"big.yaml", "larger than"},
      {std::string(5000, 'a') + ".yaml", "longer than 4096"},
  };
  for (const auto& c : cases)
    EXPECT_NE(refusal(c.path).find(c.expected), std::string::npos) << c.path << ": " << refusal(c.path);
  roots_.clear();
  EXPECT_NE(refusal("ok.yaml").find("no scene folders are configured"), std::string::npos);
}

TEST_F(ScenePaths, ScenesAreSavedOnlyInsideTheRoots) {
  EXPECT_EQ(resolveSceneSavePath("new.yaml", roots_), (root_ / "new.yaml").string());
  EXPECT_EQ(resolveSceneSavePath((root_ / "sub" / "new.yml").string(), roots_), (root_ / "sub" / "new.yml").string());
  EXPECT_EQ(resolveSceneSavePath("ok.yaml", roots_), (root_ / "ok.yaml").string());  // a file may be replaced
  EXPECT_NE(refusal((base_ / "outside" / "new.yaml").string(), true).find("outside the scene folders"),
            std::string::npos);
  EXPECT_NE(refusal("link.yaml", true).find("outside the scene folders"), std::string::npos);
  EXPECT_NE(refusal("nofolder/new.yaml", true).find("folder does not exist"), std::string::npos);
  EXPECT_NE(refusal("dir.yaml", true).find("not a regular file"), std::string::npos);
  EXPECT_NE(refusal("new.txt", true).find(".yaml"), std::string::npos);
}

TEST_F(ScenePaths, LoadSceneFileRefusesAFileTooBigToBeAScene) {
  try {
    loadSceneFile((root_ / "big.yaml").string());
    FAIL() << "a file of more than kMaxSceneFileBytes was parsed";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("larger than"), std::string::npos) << e.what();
  }
}
