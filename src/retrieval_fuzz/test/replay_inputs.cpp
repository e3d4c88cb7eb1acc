// Replays a fuzz target's committed inputs (its seed corpus and every crash the fuzzer found, kept
// in regressions/) through the target's entry point, built like the rest of the workspace. A crash
// or a broken invariant aborts this binary, which the test run counts as a failure.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

namespace {

namespace fs = std::filesystem;

std::vector<fs::path> filesIn(const fs::path& dir) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(dir))
    if (entry.is_regular_file() && entry.path().filename() != ".gitkeep") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

void replay(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  ASSERT_TRUE(in) << file;
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  SCOPED_TRACE(file.string());
  EXPECT_EQ(LLVMFuzzerTestOneInput(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size()), 0);
}

}  // namespace

TEST(FuzzReplay, SeedsAndFoundCrashes) {
  // regressions/ holds each input that once crashed the target (or broke its invariants).
  auto files = filesIn(FUZZ_CORPUS_DIR);
  ASSERT_FALSE(files.empty()) << "no seeds in " << FUZZ_CORPUS_DIR;
  const auto found = filesIn(FUZZ_REGRESSION_DIR);
  files.insert(files.end(), found.begin(), found.end());
  for (const auto& f : files) replay(f);
  std::printf("replayed %zu inputs (%zu found crashes)\n", files.size(), found.size());
}
