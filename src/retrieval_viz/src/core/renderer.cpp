#include "retrieval_viz/renderer.h"

#include <GL/gl.h>
#include <GL/osmesa.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <unordered_set>

#include "retrieval_viz/text_renderer.h"

namespace retrieval_viz {

namespace {

// Triangles of a unit primitive centred at the origin (cylinders and cones along z), wound
// counter-clockwise seen from outside.
struct Mesh {
  std::vector<float> positions, normals;
  void add(const Eigen::Vector3d& p, const Eigen::Vector3d& n) {
    for (int i = 0; i < 3; ++i) {
      positions.push_back(static_cast<float>(p[i]));
      normals.push_back(static_cast<float>(n[i]));
    }
  }
  GLsizei vertices() const { return static_cast<GLsizei>(positions.size() / 3); }
};

// The four corners of the face of a unit cube with outward normal sign * e_axis, counter-clockwise
// seen from outside.
void cubeFace(int axis, int sign, Eigen::Vector3d corners[4], Eigen::Vector3d* normal) {
  Eigen::Vector3d n = Eigen::Vector3d::Zero(), u = Eigen::Vector3d::Zero(), v = Eigen::Vector3d::Zero();
  n[axis] = sign;
  u[(axis + 1) % 3] = 1.0;
  v[(axis + 2) % 3] = 1.0;
  if (sign < 0) std::swap(u, v);  // keeps u x v = n
  corners[0] = 0.5 * (n - u - v);
  corners[1] = 0.5 * (n + u - v);
  corners[2] = 0.5 * (n + u + v);
  corners[3] = 0.5 * (n - u + v);
  *normal = n;
}

Mesh boxMesh() {
  Mesh m;
  for (int axis = 0; axis < 3; ++axis)
    for (int sign : {-1, 1}) {
      Eigen::Vector3d c[4], n;
      cubeFace(axis, sign, c, &n);
      for (int i : {0, 1, 2, 0, 2, 3}) m.add(c[i], n);
    }
  return m;
}

// Cylinder (radius 0.5, z in [-0.5, 0.5]) or cone (apex at z = 0.5) with caps.
Mesh roundMesh(bool cone, int segments) {
  Mesh m;
  const Eigen::Vector3d top(0, 0, 0.5), bottom(0, 0, -0.5);
  for (int s = 0; s < segments; ++s) {
    const double a0 = 2 * M_PI * s / segments, a1 = 2 * M_PI * (s + 1) / segments;
    const Eigen::Vector3d r0(std::cos(a0), std::sin(a0), 0), r1(std::cos(a1), std::sin(a1), 0);
    const Eigen::Vector3d b0 = bottom + 0.5 * r0, b1 = bottom + 0.5 * r1;
    if (cone) {
      // The side's normal leans up by the half angle (radius 0.5 over height 1).
      const Eigen::Vector3d n0 = (r0 + Eigen::Vector3d(0, 0, 0.5)).normalized(),
                            n1 = (r1 + Eigen::Vector3d(0, 0, 0.5)).normalized();
      m.add(b0, n0);
      m.add(b1, n1);
      m.add(top, (n0 + n1).normalized());
    } else {
      const Eigen::Vector3d t0 = top + 0.5 * r0, t1 = top + 0.5 * r1;
      m.add(b0, r0), m.add(b1, r1), m.add(t1, r1);
      m.add(b0, r0), m.add(t1, r1), m.add(t0, r0);
      m.add(top, Eigen::Vector3d::UnitZ()), m.add(t0, Eigen::Vector3d::UnitZ()), m.add(t1, Eigen::Vector3d::UnitZ());
    }
    m.add(bottom, -Eigen::Vector3d::UnitZ()), m.add(b1, -Eigen::Vector3d::UnitZ()),
        m.add(b0, -Eigen::Vector3d::UnitZ());
  }
  return m;
}

Mesh sphereMesh(int stacks, int slices) {
  Mesh m;
  auto at = [&](int i, int j) {
    const double th = M_PI * i / stacks, ph = 2 * M_PI * j / slices;
    return Eigen::Vector3d(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th));
  };
  for (int i = 0; i < stacks; ++i)
    for (int j = 0; j < slices; ++j) {
      const Eigen::Vector3d a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
      for (const Eigen::Vector3d* p : {&a, &b, &c, &a, &c, &d}) m.add(0.5 * *p, *p);
    }
  return m;
}

void drawMesh(const Mesh& mesh) {
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  glVertexPointer(3, GL_FLOAT, 0, mesh.positions.data());
  glNormalPointer(GL_FLOAT, 0, mesh.normals.data());
  glDrawArrays(GL_TRIANGLES, 0, mesh.vertices());
  glDisableClientState(GL_NORMAL_ARRAY);
  glDisableClientState(GL_VERTEX_ARRAY);
}

void multMatrix(const Eigen::Isometry3d& pose, const Eigen::Vector3d& scale) {
  const Eigen::Matrix4d m = (pose * Eigen::Scaling(scale)).matrix();
  glMultMatrixd(m.data());
}

void colour(const Rgba& c) { glColor4f(c.r, c.g, c.b, c.a); }

uint8_t byte(float v) { return static_cast<uint8_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); }

bool translucent(const Batch& b) {
  if (b.colours.empty()) return b.colour.a < 0.999f;
  return std::any_of(b.colours.begin(), b.colours.end(), [](const Rgba& c) { return c.a < 0.999f; });
}

// Lattice cell of each cube when the batch's cubes stand on a lattice of their own size
// (voxel sets): two cubes one step apart share a face, which is then drawn by neither.
struct Lattice {
  explicit Lattice(const Batch& b) : origin(b.centres.front()), size(b.size) {
    for (const auto& c : b.centres) {
      int64_t k;
      if (key(c, &k)) keys.insert(k);
    }
  }
  bool key(const Eigen::Vector3d& c, int64_t* k) const {
    const Eigen::Vector3d r = (c - origin).cwiseQuotient(size), q = r.array().round();
    if ((r - q).cwiseAbs().maxCoeff() > 1e-3 || q.cwiseAbs().maxCoeff() > 1e6) return false;
    *k = ((static_cast<int64_t>(q.x()) + (1 << 20)) << 42) | ((static_cast<int64_t>(q.y()) + (1 << 20)) << 21) |
         (static_cast<int64_t>(q.z()) + (1 << 20));
    return true;
  }
  bool occupied(const Eigen::Vector3d& c) const {
    int64_t k;
    return key(c, &k) && keys.count(k) > 0;
  }
  Eigen::Vector3d origin, size;
  std::unordered_set<int64_t> keys;
};

}  // namespace

std::string RenderOptions::validate() const {
  if (supersample < 1 || supersample > 4) return "supersample must be in [1, 4]";
  const float c[4] = {background.r, background.g, background.b, background.a};
  for (float v : c)
    if (!(v >= 0.0f && v <= 1.0f)) return "background components must be in [0, 1]";
  return "";
}

struct Renderer::Impl {
  OSMesaContext context = nullptr;
  std::vector<uint8_t> buffer;
  Mesh box = boxMesh(), cylinder = roundMesh(false, 32), cone = roundMesh(true, 32), sphere = sphereMesh(16, 32),
       small_sphere = sphereMesh(6, 10);
  std::map<std::string, std::unique_ptr<TextRenderer>> fonts;
  RenderStats stats;

  ~Impl() {
    if (context) OSMesaDestroyContext(context);
  }

  void drawSolid(const Solid& s) {
    glPushMatrix();
    multMatrix(s.pose, s.size);
    colour(s.colour);
    switch (s.type) {
      case Solid::Type::kBox:
        drawMesh(box);
        break;
      case Solid::Type::kCylinder:
        drawMesh(cylinder);
        break;
      case Solid::Type::kCone:
        drawMesh(cone);
        break;
      case Solid::Type::kSphere:
        drawMesh(sphere);
        break;
    }
    glPopMatrix();
    ++stats.solids;
  }

  // One vertex array of every cube face no neighbour covers.
  void drawCubesBatched(const Batch& b) {
    const Lattice lattice(b);
    std::vector<float> positions, normals;
    std::vector<uint8_t> colours;
    positions.reserve(b.centres.size() * 36);
    for (size_t i = 0; i < b.centres.size(); ++i) {
      const Rgba& c = b.colours.empty() ? b.colour : b.colours[i];
      const uint8_t rgba[4] = {byte(c.r), byte(c.g), byte(c.b), byte(c.a)};
      for (int axis = 0; axis < 3; ++axis)
        for (int sign : {-1, 1}) {
          Eigen::Vector3d step = Eigen::Vector3d::Zero();
          step[axis] = sign * b.size[axis];
          if (lattice.occupied(b.centres[i] + step)) continue;
          Eigen::Vector3d corners[4], n;
          cubeFace(axis, sign, corners, &n);
          for (const auto& k : corners) {
            const Eigen::Vector3d p = b.centres[i] + k.cwiseProduct(b.size);
            for (int d = 0; d < 3; ++d) {
              positions.push_back(static_cast<float>(p[d]));
              normals.push_back(static_cast<float>(n[d]));
            }
            colours.insert(colours.end(), rgba, rgba + 4);
          }
          ++stats.faces;
        }
    }
    glPushMatrix();
    multMatrix(b.frame, Eigen::Vector3d::Ones());
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, positions.data());
    glNormalPointer(GL_FLOAT, 0, normals.data());
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, colours.data());
    glDrawArrays(GL_QUADS, 0, static_cast<GLsizei>(positions.size() / 3));
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_NORMAL_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
    glPopMatrix();
  }

  // The baseline: each cube whole, vertex by vertex.
  void drawCubesImmediate(const Batch& b) {
    glPushMatrix();
    multMatrix(b.frame, Eigen::Vector3d::Ones());
    for (size_t i = 0; i < b.centres.size(); ++i) {
      colour(b.colours.empty() ? b.colour : b.colours[i]);
      glBegin(GL_QUADS);
      for (int axis = 0; axis < 3; ++axis)
        for (int sign : {-1, 1}) {
          Eigen::Vector3d corners[4], n;
          cubeFace(axis, sign, corners, &n);
          glNormal3d(n.x(), n.y(), n.z());
          for (const auto& k : corners) {
            const Eigen::Vector3d p = b.centres[i] + k.cwiseProduct(b.size);
            glVertex3d(p.x(), p.y(), p.z());
          }
          ++stats.faces;
        }
      glEnd();
    }
    glPopMatrix();
  }

  void drawSpheres(const Batch& b) {
    glPushMatrix();
    multMatrix(b.frame, Eigen::Vector3d::Ones());
    for (size_t i = 0; i < b.centres.size(); ++i) {
      glPushMatrix();
      multMatrix(Eigen::Isometry3d(Eigen::Translation3d(b.centres[i])), b.size);
      colour(b.colours.empty() ? b.colour : b.colours[i]);
      drawMesh(small_sphere);
      glPopMatrix();
    }
    glPopMatrix();
  }

  void drawBatch(const Batch& b, bool immediate) {
    stats.cubes += b.centres.size();
    if (b.spheres)
      drawSpheres(b);
    else if (immediate)
      drawCubesImmediate(b);
    else
      drawCubesBatched(b);
  }

  void drawLines(const Lines& l, double pixels_per_metre_at_1m, const ViewCamera& camera) {
    double depth = 1.0;
    Eigen::Vector2d px;
    camera.project(0.5 * (l.ends[0] + l.ends[1]), &px, &depth);
    glLineWidth(static_cast<float>(std::clamp(l.width * pixels_per_metre_at_1m / std::max(depth, 0.05), 1.0, 8.0)));
    glDisable(GL_LIGHTING);
    glBegin(GL_LINES);
    for (size_t i = 0; i < l.ends.size(); ++i) {
      colour(l.colours.empty() ? l.colour : l.colours[i]);
      glVertex3d(l.ends[i].x(), l.ends[i].y(), l.ends[i].z());
    }
    glEnd();
    glEnable(GL_LIGHTING);
  }

  TextRenderer* font(const std::string& path) {
    auto& f = fonts[path];
    if (!f) f = std::make_unique<TextRenderer>(path);
    return f->ok() ? f.get() : nullptr;
  }
};

Renderer::Renderer() : impl_(std::make_unique<Impl>()) {}
Renderer::~Renderer() = default;

bool Renderer::render(const RenderScene& scene, const ViewCamera& camera, const RenderOptions& options, Image* image,
                      std::string* error, RenderStats* stats) {
  if (const std::string bad = options.validate(); !bad.empty()) {
    *error = bad;
    return false;
  }
  Impl& im = *impl_;
  im.stats = RenderStats();
  const int ss = options.supersample, W = camera.width * ss, H = camera.height * ss;
  if (!im.context) {
    im.context = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
    if (!im.context) {
      *error = "OSMesaCreateContextExt failed";
      return false;
    }
  }
  GLint max_width = 0, max_height = 0;
  im.buffer.assign(static_cast<size_t>(W) * H * 4, 0);
  if (!OSMesaMakeCurrent(im.context, im.buffer.data(), GL_UNSIGNED_BYTE, W, H)) {
    *error = "OSMesaMakeCurrent failed for " + std::to_string(W) + " x " + std::to_string(H);
    return false;
  }
  OSMesaGetIntegerv(OSMESA_MAX_WIDTH, &max_width);
  OSMesaGetIntegerv(OSMESA_MAX_HEIGHT, &max_height);
  if (W > max_width || H > max_height) {
    *error =
        "picture larger than OSMesa allows (" + std::to_string(max_width) + " x " + std::to_string(max_height) + ")";
    return false;
  }
  OSMesaPixelStore(OSMESA_Y_UP, 0);  // row 0 is the top of the picture, as in Image

  glViewport(0, 0, W, H);
  glClearColor(options.background.r, options.background.g, options.background.b, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
  glDisable(GL_CULL_FACE);
  glEnable(GL_NORMALIZE);

  // A white headlight from slightly above and left of the eye, plus white ambient light: lit
  // colours are the material's scaled (never tinted), which is what the tests look for.
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  const GLfloat light_dir[4] = {-0.25f, 0.45f, 1.0f, 0.0f}, diffuse[4] = {0.65f, 0.65f, 0.65f, 1.0f},
                none[4] = {0, 0, 0, 1}, ambient[4] = {0.35f, 0.35f, 0.35f, 1.0f};
  glLightfv(GL_LIGHT0, GL_POSITION, light_dir);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse);
  glLightfv(GL_LIGHT0, GL_AMBIENT, none);
  glLightfv(GL_LIGHT0, GL_SPECULAR, none);
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_COLOR_MATERIAL);
  glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);

  glMatrixMode(GL_PROJECTION);
  const Eigen::Matrix4d projection = camera.projectionMatrix(), view = camera.viewMatrix();
  glLoadMatrixd(projection.data());
  glMatrixMode(GL_MODELVIEW);
  glLoadMatrixd(view.data());

  // Opaque first, then translucent ones far to near, blended over what is there without writing depth.
  struct Item {
    const Solid* solid = nullptr;
    const Batch* batch = nullptr;
    double depth = 0.0;
  };
  std::vector<Item> blended;
  const auto depthOf = [&](const Eigen::Vector3d& p) { return (camera.optical_in_world.inverse() * p).z(); };
  for (const Solid& s : scene.solids)
    if (s.colour.a < 0.999f)
      blended.push_back({&s, nullptr, depthOf(s.pose.translation())});
    else
      im.drawSolid(s);
  for (const Batch& b : scene.batches) {
    if (translucent(b)) {
      Eigen::Vector3d mean = Eigen::Vector3d::Zero();
      for (const auto& c : b.centres) mean += c;
      blended.push_back({nullptr, &b, depthOf(b.frame * (mean / static_cast<double>(b.centres.size())))});
    } else {
      im.drawBatch(b, options.immediate_batches);
    }
  }
  const double pixels_per_metre = camera.focalPixels() * ss;
  for (const Lines& l : scene.lines) im.drawLines(l, pixels_per_metre, camera);

  std::sort(blended.begin(), blended.end(), [](const Item& a, const Item& b) { return a.depth > b.depth; });
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glDepthMask(GL_FALSE);
  glEnable(GL_CULL_FACE);  // one layer of each translucent shell: its faces towards the eye
  glCullFace(GL_BACK);
  for (const Item& it : blended)
    if (it.solid)
      im.drawSolid(*it.solid);
    else
      im.drawBatch(*it.batch, options.immediate_batches);
  glDisable(GL_CULL_FACE);
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
  glFinish();
  if (const GLenum e = glGetError(); e != GL_NO_ERROR) {
    *error = "OpenGL error " + std::to_string(e);
    return false;
  }

  Image out;
  out.width = W;
  out.height = H;
  out.rgba = im.buffer;
  if (ss > 1) out = resized(out, camera.width, camera.height);
  for (uint8_t* p = out.rgba.data() + 3; p < out.rgba.data() + out.rgba.size(); p += 4) *p = 255;

  if (!options.font.empty() && !scene.labels.empty()) {
    TextRenderer* text = im.font(options.font);
    if (!text) {
      *error = "cannot load the label font '" + options.font + "'";
      return false;
    }
    for (const Label& l : scene.labels) {
      Eigen::Vector2d px;
      double depth = 0.0;
      if (!camera.project(l.position, &px, &depth)) continue;
      const int pixels = static_cast<int>(std::clamp(l.height * camera.focalPixels() / depth, 11.0, 30.0));
      text->draw(l.text, px.x(), px.y(), pixels, l.colour, &out);
      ++im.stats.labels;
    }
  }
  *image = std::move(out);
  if (stats) *stats = im.stats;
  return true;
}

}  // namespace retrieval_viz
