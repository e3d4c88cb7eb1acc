#include "retrieval_viz/output_path.h"

#include <algorithm>
#include <filesystem>

namespace retrieval_viz {

namespace fs = std::filesystem;

namespace {

// True when `path` (both normal and absolute) is `root` or lies below it.
bool within(const fs::path& root, const fs::path& path) {
  const auto r = std::distance(root.begin(), root.end()), p = std::distance(path.begin(), path.end());
  return p >= r && std::equal(root.begin(), root.end(), path.begin());
}

}  // namespace

bool resolveOutputPath(const std::string& allowed_dir, const std::string& requested, std::string* resolved,
                       std::string* error) {
  if (requested.empty()) {
    *error = "empty path";
    return false;
  }
  if (requested.find('\0') != std::string::npos) {
    *error = "the path holds a NUL character";
    return false;
  }
  std::error_code ec;
  fs::create_directories(allowed_dir, ec);
  fs::path root = fs::weakly_canonical(fs::absolute(allowed_dir, ec), ec).lexically_normal();
  if (root.has_parent_path() && !root.has_filename()) root = root.parent_path();  // no trailing separator
  if (ec || !fs::is_directory(root)) {
    *error = "the output folder '" + allowed_dir + "' cannot be made";
    return false;
  }
  fs::path p = fs::path(requested).is_absolute() ? fs::path(requested) : root / requested;
  p = p.lexically_normal();
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext != ".png" || p.filename() == ".png") {
    *error = "'" + requested + "' must name a .png file";
    return false;
  }
  if (!within(root, p) || p.parent_path().empty()) {
    *error = "'" + requested + "' lies outside the output folder " + root.string();
    return false;
  }
  // Down from the folder one step at a time, so that no link on the way leads out and nothing is
  // made outside: each step must really lie inside.
  fs::path folder = root;
  for (const fs::path& step : p.parent_path().lexically_relative(root)) {
    if (step == ".") continue;
    folder /= step;
    if (!fs::exists(folder, ec)) fs::create_directory(folder, ec);
    const fs::path real = fs::canonical(folder, ec);
    if (ec || !within(root, real) || !fs::is_directory(real)) {
      *error = "'" + requested + "' lies outside the output folder " + root.string() + " (through a link) or " +
               folder.string() + " cannot be made";
      return false;
    }
    folder = real;
  }
  const fs::path real_parent = folder;
  const fs::path target = real_parent / p.filename();
  if (fs::is_symlink(target, ec) || fs::is_directory(target, ec)) {
    *error = "'" + requested + "' is a link or a folder";
    return false;
  }
  *resolved = target.string();
  return true;
}

}  // namespace retrieval_viz
