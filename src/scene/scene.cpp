#include "hump/scene/scene.hpp"

namespace hump {

const char* shape_kind(const Shape& shape) {
  struct Visitor {
    const char* operator()(const Box&) const { return "box"; }
    const char* operator()(const Cylinder&) const { return "cylinder"; }
    const char* operator()(const Sphere&) const { return "sphere"; }
  };
  return std::visit(Visitor{}, shape);
}

const Object* Scene::find_object(const std::string& name) const {
  for (const auto& o : objects)
    if (o.name == name) return &o;
  return nullptr;
}

const Target* Scene::find_target(const std::string& name) const {
  for (const auto& t : targets)
    if (t.name == name) return &t;
  return nullptr;
}

}  // namespace hump
