// The stage strip of a retrieval (the paper's Fig. 3 as pictures of our own run): which moments of
// a /retrieve_object goal get a picture, and the montage of the pictures taken.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "retrieval_viz/image.h"
#include "retrieval_viz/text_renderer.h"

namespace retrieval_viz {

// Fed the goal's feedback stages in order ("ias", "sas", "planning", "fas", ..., "done", then
// "execute: step 0 pick", ..., "execute: target retrieve done"), it names the picture to take
// now, or "": "initial" at the first feedback, "after_ias" / "after_dias" / "after_sas" /
// "after_fas" when the run leaves a sensing stage, "relocation_N" when the arm has retreated from
// the N-th placement, "retrieved" when the target is out. At the result, "planned" or "failed"
// unless "retrieved" was taken.
class StripPolicy {
 public:
  void reset();
  std::string onFeedback(const std::string& stage);
  std::string onResult(bool success);

 private:
  bool started_ = false, retrieved_ = false;
  std::string stage_;
};

// The pictures side by side in rows of `columns`, each scaled to `tile_width` (aspect kept) with
// "(a) initial", "(b) after ias", ... written under it; `text` may be null (no captions).
Image montage(const std::vector<std::pair<std::string, Image>>& pictures, int columns, int tile_width,
              TextRenderer* text);

}  // namespace retrieval_viz
