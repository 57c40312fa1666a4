# The humanoid arm: MuJoCo (Debian libmujoco-dev) with the model compiled in, so the library
# needs no data files at run time. configure_file re-runs when humanoid_arm.xml changes.
file(READ natgrad/arm/humanoid_arm.xml NATGRAD_ARM_MJCF)
configure_file(natgrad/arm/humanoid_arm_model.cc.in "${CMAKE_CURRENT_BINARY_DIR}/humanoid_arm_model.cc"
               @ONLY)
natgrad_library(arm ROOT "${CMAKE_CURRENT_SOURCE_DIR}"
  SOURCES natgrad/arm/humanoid_arm.cc natgrad/arm/inverse_kinematics.cc
          "${CMAKE_CURRENT_BINARY_DIR}/humanoid_arm_model.cc"
  PUBLIC natgrad::dmp
  PRIVATE mujoco::mujoco Ceres::ceres)
