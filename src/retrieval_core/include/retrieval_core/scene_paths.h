// Which scene files a request from outside (the driver's ~load_scene, ~generate_scene's save_path)
// may name: only files inside a few configured folders, so that no caller on the ROS graph can make
// the simulator read or write anywhere else. ROS-free.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace retrieval_core {

// The real path of a readable scene file: `path` names a regular .yaml/.yml file of at most
// kMaxSceneFileBytes whose real path (symlinks and `..` resolved) lies inside the real path of one
// of `roots` (folders); a relative path is looked up in each root in turn. Throws SceneError
// saying what is wrong (empty, NUL byte, suffix, outside the roots, missing, not a file, too big).
std::string resolveScenePath(const std::string& path, const std::vector<std::string>& roots);

// The real path a scene file may be written to: as above, but the file need not exist (its folder
// must, inside a root; a relative path goes into the first root); an existing one must be a file.
std::string resolveSceneSavePath(const std::string& path, const std::vector<std::string>& roots);

}  // namespace retrieval_core
