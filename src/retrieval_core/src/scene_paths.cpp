#include "retrieval_core/scene_paths.h"

#include <algorithm>
#include <filesystem>
#include <iterator>
#include <system_error>

#include "retrieval_core/scene_file.h"

namespace retrieval_core {

namespace fs = std::filesystem;

namespace {

[[noreturn]] void refuse(const std::string& path, const std::string& why) { throw SceneError(path + ": " + why); }

std::string rootList(const std::vector<std::string>& roots) {
  std::string s;
  for (const auto& r : roots) s += (s.empty() ? "" : ", ") + r;
  return "[" + s + "]";
}

void checkName(const std::string& path, const std::vector<std::string>& roots) {
  if (path.empty()) refuse("<empty path>", "no scene file named");
  if (path.find('\0') != std::string::npos) refuse("<path with a NUL byte>", "not a file name");
  if (path.size() > 4096) refuse(path.substr(0, 64) + "...", "path longer than 4096 characters");
  const std::string ext = fs::path(path).extension().string();
  if (ext != ".yaml" && ext != ".yml") refuse(path, "a scene file must end in .yaml or .yml");
  if (roots.empty()) refuse(path, "no scene folders are configured (~scene_roots)");
}

// True when `p` (a real path) lies inside the real path of the folder `root`.
bool inside(const fs::path& p, const std::string& root) {
  std::error_code ec;
  const fs::path r = fs::weakly_canonical(root, ec);
  if (ec || !fs::is_directory(r, ec)) return false;
  const auto [r_at, p_at] = std::mismatch(r.begin(), r.end(), p.begin(), p.end());
  return r_at == r.end() || (std::next(r_at) == r.end() && r_at->empty());  // "/a/b/" holds "/a/b/c"
}

// Candidates for `path`: itself when absolute, else under each root.
std::vector<fs::path> candidates(const std::string& path, const std::vector<std::string>& roots) {
  if (fs::path(path).is_absolute()) return {fs::path(path)};
  std::vector<fs::path> out;
  for (const auto& r : roots) out.push_back(fs::path(r) / path);
  return out;
}

}  // namespace

std::string resolveScenePath(const std::string& path, const std::vector<std::string>& roots) {
  checkName(path, roots);
  bool escapes = false;  // some candidate's real path lies outside every root
  for (const fs::path& c : candidates(path, roots)) {
    std::error_code ec;
    const fs::path real = fs::weakly_canonical(c, ec);
    if (ec) continue;
    bool allowed = false;
    for (const auto& r : roots) allowed |= inside(real, r);
    if (!allowed) {
      escapes = true;
      continue;
    }
    if (!fs::exists(real, ec)) continue;
    if (!fs::is_regular_file(real, ec)) refuse(path, "not a regular file");
    const auto size = fs::file_size(real, ec);
    if (ec) refuse(path, "cannot read its size: " + ec.message());
    if (size > kMaxSceneFileBytes)
      refuse(path, "larger than " + std::to_string(kMaxSceneFileBytes) + " bytes (" + std::to_string(size) + ")");
    return real.string();
  }
  if (escapes) refuse(path, "outside the scene folders " + rootList(roots) + " (~scene_roots)");
  refuse(path, "no such scene file in the scene folders " + rootList(roots));
}

std::string resolveSceneSavePath(const std::string& path, const std::vector<std::string>& roots) {
  checkName(path, roots);
  const fs::path target = fs::path(path).is_absolute() ? fs::path(path) : fs::path(roots.front()) / path;
  std::error_code ec;
  const fs::path real = fs::weakly_canonical(target, ec);
  if (ec) refuse(path, "cannot resolve: " + ec.message());
  bool allowed = false;
  for (const auto& r : roots) allowed |= inside(real, r);
  if (!allowed) refuse(path, "outside the scene folders " + rootList(roots) + " (~scene_roots)");
  if (!fs::is_directory(real.parent_path(), ec)) refuse(path, "its folder does not exist");
  if (fs::exists(real, ec) && !fs::is_regular_file(real, ec)) refuse(path, "exists and is not a regular file");
  return real.string();
}

}  // namespace retrieval_core
