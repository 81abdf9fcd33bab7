<mujoco model="test_16_left_handle">
  <compiler angle="radian" autolimits="true" />
  <asset>
    <material name="obj_mat_body" rgba="0.9 0.88 0.84 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_panel" rgba="0.7 0.52 0.34 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_handle" rgba="0.72 0.72 0.74 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_plinth" rgba="0.54 0.528 0.504 1" specular="0.3" shininess="0.3" />
  </asset>
  <worldbody>
    <geom name="obj_wall_left" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.0735 0.4805 0.8579" size="0.05 0.24 0.8579" />
    <geom name="obj_wall_right" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.0735 -0.4805 0.8579" size="0.05 0.24 0.8579" />
    <geom name="obj_wall_lintel" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.0735 0 1.5508" size="0.05 0.2405 0.165" />
    <body name="obj_part" pos="0.0205 0.2705 0.7139">
      <inertial pos="-0.011104 -0.274138 0.003288" mass="4.6644" fullinertia="0.87127 0.75629 0.115725 -0.000831 0.000751 0.003197" />
      <joint name="obj_joint" type="hinge" pos="0 0 0" axis="0 0 -1" range="0 1.5305" damping="0.6293" frictionloss="0.8318" stiffness="0.3769" springref="-0.0445" armature="0.01" />
      <geom name="obj_panel" type="box" material="obj_mat_panel" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.01025 -0.2705 0" size="0.01025 0.2705 0.7019" />
      <geom name="handle_grip" type="box" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.0686 -0.4826 0.1917" size="0.00755 0.00765 0.0649" />
      <geom name="handle_leg_0" type="box" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.04455 -0.4826 0.1324" size="0.02405 0.00765 0.0056" />
      <geom name="handle_leg_1" type="box" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.04455 -0.4826 0.251" size="0.02405 0.00765 0.0056" />
    </body>
  </worldbody>
</mujoco>
