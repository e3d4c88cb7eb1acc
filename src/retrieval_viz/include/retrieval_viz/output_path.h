// Where a snapshot may be written: only inside one output folder (the node's ~output_dir), so a
// service call can never overwrite a file elsewhere.
#pragma once

#include <string>

namespace retrieval_viz {

// `requested` relative to `allowed_dir` (or absolute) as a .png path inside it, with the folders up
// to it created; false with `error` for an empty path, another extension, a path that leaves the
// folder (through "..", or a symbolic link pointing out), or one that names a folder.
bool resolveOutputPath(const std::string& allowed_dir, const std::string& requested, std::string* resolved,
                       std::string* error);

}  // namespace retrieval_viz
