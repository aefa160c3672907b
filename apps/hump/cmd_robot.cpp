// `hump robot`: what the planner knows of a robot — key points at a posture, link shapes and
// the covering spheres — as JSON.
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "hump/io/input_error.hpp"
#include "hump/robot/aros.hpp"
#include "hump/robot/collision.hpp"
#include "hump/robot/kinematics.hpp"
#include "robot_option.hpp"

namespace hump::cli {

namespace {

nlohmann::json vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

struct RobotArgs {
  RobotChoice robot;
  bool spheres = false;
};

int run_robot(const RobotArgs& args) {
  const RobotModel model = load_robot(args.robot);
  const Kinematics kin(model);
  KinematicsData data = kin.make_data();
  kin.forward(model.home, data);

  nlohmann::json out;
  out["name"] = model.name;
  out["dof"] = model.dof();
  out["posture"] = "home";
  for (int key = 0; key < kKeyPointCount; ++key)
    out["key_points"][std::string(key_point_name(key))] = vec(kin.point(data, key));
  const auto& X = data.X_WF[kin.palm_frame()];
  out["hand_axes"] = {{"x_H", vec(X.linear().col(0))},
                      {"y_H", vec(X.linear().col(1))},
                      {"z_H", vec(X.linear().col(2))}};
  if (args.spheres) {
    const auto spheres = make_collision_spheres(model, kin);
    nlohmann::json list = nlohmann::json::array();
    for (const auto& s : spheres)
      list.push_back({{"link", s.link}, {"center", vec(sphere_center(data, s))},
                      {"radius", s.radius}});
    out["spheres"] = list;
    out["sphere_count"] = spheres.size();
  }
  std::cout << out.dump(2) << "\n";
  return kExitOk;
}

}  // namespace

Command add_robot_command(CLI::App& root) {
  auto args = std::make_shared<RobotArgs>();
  CLI::App* sub = root.add_subcommand("robot", "Print a robot's key points, axes and collision spheres (JSON, SI)");
  add_robot_options(*sub, args->robot);
  sub->add_flag("--spheres", args->spheres, "Include the covering collision spheres");
  return {sub, [args] { return run_robot(*args); }};
}

}  // namespace hump::cli
