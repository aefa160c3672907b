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
  const fs::path normal = dir.lexically_normal();  // "panda/" names the robot too
  const std::string name =
      (normal.filename().empty() ? normal.parent_path() : normal).filename().string();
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
  if (spheres == MbmSpheres::kCover) {
    o.spheres = SphereSource::kCover;
    return read_urdf_robot(o);
  }
  o.grow_spheres = spheres == MbmSpheres::kGrown;
  return read_urdf_robot_spherized(o, need(name + "_spherized.urdf"));
}

}  // namespace hump
