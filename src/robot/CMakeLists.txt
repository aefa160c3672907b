# Sources of the robot module.
target_sources(hump PRIVATE aros.cpp collision.cpp hand.cpp kinematics.cpp)
# Sphere covers of collision shapes (meshes, boxes, cylinders) for URDF robots.
target_sources(hump PRIVATE sphere_cover.cpp)
# Sphere covers of collision shapes (meshes, boxes, cylinders) for URDF robots.
target_sources(hump PRIVATE sphere_cover.cpp)
