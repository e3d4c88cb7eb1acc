// Off-screen OpenGL with OSMesa (Mesa's software rasteriser, llvmpipe: no X, no GPU): a
// RenderScene seen through a ViewCamera into an Image. Opaque things first, then translucent ones
// far to near without depth writes; cube batches as one vertex array each with the faces two
// neighbouring cubes share left out; labels drawn into the finished picture. One context per
// Renderer, made current on the calling thread for each picture: use one Renderer per thread.
#pragma once

#include <memory>
#include <string>

#include "retrieval_viz/image.h"
#include "retrieval_viz/render_scene.h"
#include "retrieval_viz/view_camera.h"

namespace retrieval_viz {

struct RenderOptions {
  Rgba background{1.0f, 1.0f, 1.0f, 1.0f};
  int supersample = 1;  // draw n times larger and scale down (anti-aliasing), 1..4
  std::string font;     // TrueType file for the labels; "" draws none
  // The benchmark's baseline: every cube of every batch drawn whole with glBegin/glEnd calls.
  bool immediate_batches = false;
  std::string validate() const;  // "" when usable
};

struct RenderStats {
  size_t solids = 0, cubes = 0, faces = 0, labels = 0;  // faces: of batch cubes actually drawn
};

class Renderer {
 public:
  Renderer();
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // False with `error` when OSMesa cannot make the context or the options make no sense.
  bool render(const RenderScene& scene, const ViewCamera& camera, const RenderOptions& options, Image* image,
              std::string* error, RenderStats* stats = nullptr);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace retrieval_viz
