// The robot of a MotionBenchMaker folder: its URDF's links, joints and meshes, its SRDF's group,
// and the spheres of its spherized URDF (or a cover of its meshes).
#include <filesystem>

#include "hump/io/input_error.hpp"
#include "hump/io/mbm_problem.hpp"
#include "hump/io/urdf_robot.hpp"

namespace hump {

RobotModel read_mbm_robot(const std::string& robot_dir, MbmSpheres spheres,
                          const Eigen::Isometry3d& hand_offset) {
  namespace fs = std::filesystem;
  const fs::path dir(robot_dir);
  const std::string name = fs::path(robot_dir).lexically_normal().filename().empty()
                               ? fs::path(robot_dir).lexically_normal().parent_path().filename().string()
                               : fs::path(robot_dir).lexically_normal().filename().string();
  auto need = [&](const std::string& file) {
    const fs::path p = dir / file;
    if (!fs::is_regular_file(p))
      throw InputError(p.string(), 0, 0, "",
                       "found no such file, expected the robot folder to hold " + name + ".urdf, " +
                           name + ".srdf and " + name + "_spherized.urdf (" + kMbmDataMissing + ")");
    return p.string();
  };
  UrdfRobotOptions o;
  o.urdf = need(name + ".urdf");
  o.srdf = need(name + ".srdf");
  o.hand_offset = hand_offset;
  o.spheres = spheres == MbmSpheres::kCover ? SphereSource::kCover : SphereSource::kNone;
  RobotModel robot = read_urdf_robot(o);
  if (spheres == MbmSpheres::kCover) return robot;
  // The spherized URDF has the same links and joints, its collisions are spheres.
  UrdfRobotOptions s = o;
  s.spheres = SphereSource::kUrdfSpheres;
  s.urdf = need(name + "_spherized.urdf");
  const RobotModel spherized = read_urdf_robot(s);
  if (spherized.chain.size() != robot.chain.size())
    throw InputError(s.urdf, 0, 0, "robot",
                     "found " + std::to_string(spherized.chain.size()) + " links, expected the " +
                         std::to_string(robot.chain.size()) + " of " + o.urdf);
  for (std::size_t i = 0; i < robot.chain.size(); ++i)
    if (spherized.chain[i].link != robot.chain[i].link)
      throw InputError(s.urdf, 0, 0, "link",
                       "found " + spherized.chain[i].link + ", expected " + robot.chain[i].link +
                           " as in " + o.urdf);
  robot.shapes.spheres = spherized.shapes.spheres;
  return robot;
}

}  // namespace hump
