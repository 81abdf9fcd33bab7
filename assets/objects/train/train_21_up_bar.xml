<mujoco model="train_21_up_bar">
  <compiler angle="radian" autolimits="true" />
  <asset>
    <material name="obj_mat_body" rgba="0.9 0.88 0.84 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_panel" rgba="0.58 0.64 0.5 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_handle" rgba="0.72 0.72 0.74 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_plinth" rgba="0.54 0.528 0.504 1" specular="0.3" shininess="0.3" />
  </asset>
  <worldbody>
    <geom name="obj_carcass_left" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.17965 0.20315 0.7304" size="0.15845 0.009 0.2094" />
    <geom name="obj_carcass_right" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.17965 -0.20315 0.7304" size="0.15845 0.009 0.2094" />
    <geom name="obj_carcass_bottom" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.17965 0 0.53" size="0.15845 0.19415 0.009" />
    <geom name="obj_carcass_top" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.17965 0 0.9308" size="0.15845 0.19415 0.009" />
    <geom name="obj_carcass_back" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.3291 0 0.7304" size="0.009 0.19415 0.1914" />
    <geom name="obj_wall" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.3531 0 0.7" size="0.015 0.56215 0.7" />
    <body name="obj_part" pos="0.0182 0 0.9398">
      <inertial pos="-0.01864 0 -0.23551" mass="0.9857" fullinertia="0.028109 0.015373 0.013647 0 -0.001126 0" />
      <joint name="obj_joint" type="hinge" pos="0 0 0" axis="0 1 0" range="0 1.6764" damping="0.1205" frictionloss="0.2808" stiffness="0.1139" springref="-0.0368" armature="0.01" />
      <geom name="obj_panel" type="box" material="obj_mat_panel" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.0091 0 -0.2094" size="0.0091 0.21215 0.2094" />
      <geom name="handle_bar" type="cylinder" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" fromto="-0.0658 -0.1273 -0.3553 -0.0658 0.1273 -0.3553" size="0.00975" />
      <geom name="handle_post_0" type="cylinder" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" fromto="-0.0182 -0.0962 -0.3553 -0.0658 -0.0962 -0.3553" size="0.0065" />
      <geom name="handle_post_1" type="cylinder" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" fromto="-0.0182 0.0962 -0.3553 -0.0658 0.0962 -0.3553" size="0.0065" />
    </body>
  </worldbody>
</mujoco>
