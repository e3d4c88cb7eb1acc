#include "retrieval_core/scene_file.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

namespace retrieval_core {

namespace {

[[noreturn]] void fail(const std::string& source, const std::string& field, const std::string& what) {
  throw SceneError(source + ": " + field + ": " + what);
}

// Keys must be plain names, each allowed and given once (yaml-cpp keeps duplicates silently).
void checkKeys(const YAML::Node& node, const std::set<std::string>& allowed, const std::string& source,
               const std::string& where) {
  if (!node.IsMap()) fail(source, where.empty() ? "<document>" : where, "must be a mapping");
  std::set<std::string> seen;
  for (const auto& kv : node) {
    if (!kv.first.IsScalar()) fail(source, where.empty() ? "<root>" : where, "keys must be plain names");
    const std::string key = kv.first.Scalar();
    const std::string field = where.empty() ? key : where + "." + key;
    if (!allowed.count(key)) fail(source, field, "unknown key");
    if (!seen.insert(key).second) fail(source, field, "given twice");
  }
}

double number(const YAML::Node& node, const std::string& key, const std::string& source, const std::string& where,
              const double* fallback = nullptr) {
  const std::string field = where.empty() ? key : where + "." + key;
  if (!node[key]) {
    if (fallback) return *fallback;
    fail(source, field, "missing");
  }
  double v;
  try {
    v = node[key].as<double>();
  } catch (const YAML::Exception&) {
    fail(source, field, "must be a number");
  }
  if (!std::isfinite(v)) fail(source, field, "must be finite");
  return v;
}

std::string text(const YAML::Node& node, const std::string& key, const std::string& source, const std::string& where) {
  const std::string field = where + "." + key;
  if (!node[key]) fail(source, field, "missing");
  if (!node[key].IsScalar()) fail(source, field, "must be a string");
  const std::string s = node[key].Scalar();
  if (s.empty()) fail(source, field, "must not be empty");
  return s;
}

std::string fmt(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

void positive(double v, const std::string& source, const std::string& field) {
  if (!(v > 0.0)) fail(source, field, "must be > 0 (got " + fmt(v) + ")");
}

SceneObject parseObject(const YAML::Node& n, const std::string& source, const std::string& where) {
  checkKeys(n, {"name", "class", "shape", "size", "radius", "height", "x", "y", "yaw", "target"}, source, where);
  SceneObject o;
  o.name = text(n, "name", source, where);
  o.cls = text(n, "class", source, where);
  const std::string shape = text(n, "shape", source, where);
  if (shape == "box") {
    o.shape = ShapeType::kBox;
    if (!n["size"]) fail(source, where + ".size", "missing (a box needs size: [x, y, z])");
    if (n["radius"] || n["height"]) fail(source, where + ".radius", "a box takes size, not radius/height");
    if (!n["size"].IsSequence() || n["size"].size() != 3) fail(source, where + ".size", "must be a list of 3 numbers");
    for (int i = 0; i < 3; ++i) {
      const std::string field = where + ".size[" + std::to_string(i) + "]";
      try {
        o.size[i] = n["size"][i].as<double>();
      } catch (const YAML::Exception&) {
        fail(source, field, "must be a number");
      }
      if (!std::isfinite(o.size[i])) fail(source, field, "must be finite");
      positive(o.size[i], source, field);
    }
  } else if (shape == "cylinder") {
    o.shape = ShapeType::kCylinder;
    if (n["size"]) fail(source, where + ".size", "a cylinder takes radius and height, not size");
    const double r = number(n, "radius", source, where), h = number(n, "height", source, where);
    positive(r, source, where + ".radius");
    positive(h, source, where + ".height");
    o.size = Eigen::Vector3d(2 * r, 2 * r, h);
  } else {
    fail(source, where + ".shape", "must be 'box' or 'cylinder' (got '" + shape + "')");
  }
  const double zero = 0.0;
  o.pose.x = number(n, "x", source, where);
  o.pose.y = number(n, "y", source, where);
  o.pose.yaw = number(n, "yaw", source, where, &zero);
  if (n["target"]) {
    try {
      o.target = n["target"].as<bool>();
    } catch (const YAML::Exception&) {
      fail(source, where + ".target", "must be true or false");
    }
  }
  return o;
}

void validateWithSource(const Scene& s, const std::string& source) {
  const Cabinet& c = s.cabinet;
  positive(c.depth, source, "cabinet.depth");
  positive(c.width, source, "cabinet.width");
  positive(c.height, source, "cabinet.height");
  positive(c.wall_thickness, source, "cabinet.wall_thickness");
  if (s.objects.empty()) fail(source, "objects", "must list at least the target");
  std::set<std::string> names;
  int targets = 0;
  for (size_t i = 0; i < s.objects.size(); ++i) {
    const SceneObject& o = s.objects[i];
    const std::string where = "objects[" + std::to_string(i) + "]";
    if (!names.insert(o.name).second) fail(source, where + ".name", "duplicate name '" + o.name + "'");
    for (int k = 0; k < 3; ++k) positive(o.size[k], source, where + (o.shape == ShapeType::kBox ? ".size" : ".radius"));
    if (o.height() > c.height) fail(source, where + ".height", "taller than the cabinet (" + fmt(o.height()) + " > " + fmt(c.height) + ")");
    // Inside the cabinet: the footprint's bounding circle must fit in the floor rectangle.
    const double r = o.footprintRadius();
    if (o.pose.x - r < 0 || o.pose.x + r > c.depth || std::abs(o.pose.y) + r > 0.5 * c.width)
      fail(source, where, "'" + o.name + "' lies (partly) outside the cabinet floor");
    targets += o.target;
    for (size_t j = 0; j < i; ++j)
      if (footprintsOverlap(o, s.objects[j]))
        fail(source, where, "'" + o.name + "' overlaps objects[" + std::to_string(j) + "] '" + s.objects[j].name + "'");
  }
  if (targets == 0) fail(source, "objects", "no object has target: true");
  if (targets > 1) fail(source, "objects", "more than one object has target: true");
}

}  // namespace

void validateScene(const Scene& scene) { validateWithSource(scene, scene.name.empty() ? "<scene>" : scene.name); }

Scene parseScene(const std::string& yaml_text, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw SceneError(source + ": not valid YAML: " + e.what());
  }
  checkKeys(root, {"name", "cabinet", "objects"}, source, "");
  Scene s;
  s.name = "unnamed";
  if (root["name"]) {
    if (!root["name"].IsScalar()) fail(source, "name", "must be a string");
    s.name = root["name"].Scalar();
  }
  if (!root["cabinet"]) fail(source, "cabinet", "missing");
  const YAML::Node cab = root["cabinet"];
  checkKeys(cab, {"pose", "depth", "width", "height", "wall_thickness"}, source, "cabinet");
  s.cabinet.depth = number(cab, "depth", source, "cabinet");
  s.cabinet.width = number(cab, "width", source, "cabinet");
  s.cabinet.height = number(cab, "height", source, "cabinet");
  const double default_wall = 0.03;
  s.cabinet.wall_thickness = number(cab, "wall_thickness", source, "cabinet", &default_wall);
  if (cab["pose"]) {
    const YAML::Node p = cab["pose"];
    checkKeys(p, {"x", "y", "z", "yaw"}, source, "cabinet.pose");
    const double zero = 0.0;
    s.cabinet.x = number(p, "x", source, "cabinet.pose");
    s.cabinet.y = number(p, "y", source, "cabinet.pose");
    s.cabinet.z = number(p, "z", source, "cabinet.pose", &zero);
    s.cabinet.yaw = number(p, "yaw", source, "cabinet.pose", &zero);
  } else {
    s.cabinet = defaultCabinetPlacement(s.cabinet);
  }
  if (!root["objects"]) fail(source, "objects", "missing");
  if (!root["objects"].IsSequence()) fail(source, "objects", "must be a list");
  for (size_t i = 0; i < root["objects"].size(); ++i)
    s.objects.push_back(parseObject(root["objects"][i], source, "objects[" + std::to_string(i) + "]"));
  validateWithSource(s, source);
  return s;
}

Scene loadSceneFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SceneError(path + ": cannot open scene file");
  std::string text(kMaxSceneFileBytes + 1, '\0');
  in.read(&text[0], static_cast<std::streamsize>(text.size()));
  if (in.bad()) throw SceneError(path + ": cannot read scene file");
  if (static_cast<size_t>(in.gcount()) > kMaxSceneFileBytes)
    throw SceneError(path + ": larger than " + std::to_string(kMaxSceneFileBytes) + " bytes");
  text.resize(static_cast<size_t>(in.gcount()));
  return parseScene(text, path);
}

std::vector<Scene> loadSceneFolder(const std::string& folder) {
  std::vector<std::string> files;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(folder, ec))
    if (entry.path().extension() == ".yaml") files.push_back(entry.path().string());
  if (ec) throw SceneError(folder + ": cannot read the folder (" + ec.message() + ")");
  if (files.empty()) throw SceneError(folder + ": no *.yaml scene file");
  std::sort(files.begin(), files.end());
  std::vector<Scene> scenes;
  for (const std::string& f : files) scenes.push_back(loadSceneFile(f));
  return scenes;
}

std::string sceneToYaml(const Scene& s) {
  YAML::Emitter out;
  out.SetDoublePrecision(6);
  out << YAML::BeginMap << YAML::Key << "name" << YAML::Value << s.name;
  out << YAML::Key << "cabinet" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "pose" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "x" << YAML::Value
      << s.cabinet.x << YAML::Key << "y" << YAML::Value << s.cabinet.y << YAML::Key << "z" << YAML::Value << s.cabinet.z
      << YAML::Key << "yaw" << YAML::Value << s.cabinet.yaw << YAML::EndMap;
  out << YAML::Key << "depth" << YAML::Value << s.cabinet.depth << YAML::Key << "width" << YAML::Value << s.cabinet.width
      << YAML::Key << "height" << YAML::Value << s.cabinet.height << YAML::Key << "wall_thickness" << YAML::Value
      << s.cabinet.wall_thickness << YAML::EndMap;
  out << YAML::Key << "objects" << YAML::Value << YAML::BeginSeq;
  for (const auto& o : s.objects) {
    out << YAML::Flow << YAML::BeginMap << YAML::Key << "name" << YAML::Value << o.name << YAML::Key << "class"
        << YAML::Value << o.cls << YAML::Key << "shape" << YAML::Value << shapeName(o.shape);
    if (o.shape == ShapeType::kBox)
      out << YAML::Key << "size" << YAML::Value << YAML::Flow << YAML::BeginSeq << o.size.x() << o.size.y() << o.size.z()
          << YAML::EndSeq;
    else
      out << YAML::Key << "radius" << YAML::Value << o.radius() << YAML::Key << "height" << YAML::Value << o.height();
    out << YAML::Key << "x" << YAML::Value << o.pose.x << YAML::Key << "y" << YAML::Value << o.pose.y << YAML::Key
        << "yaw" << YAML::Value << o.pose.yaw;
    if (o.target) out << YAML::Key << "target" << YAML::Value << true;
    out << YAML::EndMap;
  }
  out << YAML::EndSeq << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

void saveSceneFile(const Scene& scene, const std::string& path) {
  std::ofstream f(path);
  if (!f) throw SceneError(path + ": cannot write scene file");
  f << sceneToYaml(scene);
}

}  // namespace retrieval_core
