<mujoco model="test_09_down_bar">
  <compiler angle="radian" autolimits="true" />
  <asset>
    <material name="obj_mat_body" rgba="0.8 0.74 0.62 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_panel" rgba="0.36 0.46 0.58 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_handle" rgba="0.72 0.72 0.74 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_plinth" rgba="0.48 0.444 0.372 1" specular="0.3" shininess="0.3" />
  </asset>
  <worldbody>
    <geom name="obj_carcass_left" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.1918 0.29185 0.2982" size="0.1713 0.009 0.1837" />
    <geom name="obj_carcass_right" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.1918 -0.29185 0.2982" size="0.1713 0.009 0.1837" />
    <geom name="obj_carcass_bottom" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.1918 0 0.1235" size="0.1713 0.28285 0.009" />
    <geom name="obj_carcass_top" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.1918 0 0.4729" size="0.1713 0.28285 0.009" />
    <geom name="obj_carcass_back" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.3541 0 0.2982" size="0.009 0.28285 0.1657" />
    <geom name="obj_plinth" type="box" material="obj_mat_plinth" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.2068 0 0.05725" size="0.1363 0.28085 0.05725" />
    <body name="obj_part" pos="0.0175 0 0.1145">
      <inertial pos="-0.024196 0 0.221756" mass="0.7422" fullinertia="0.027432 0.009257 0.019153 0 0.001118 0" />
      <joint name="obj_joint" type="hinge" pos="0 0 0" axis="0 -1 0" range="0 1.2004" damping="0.0716" frictionloss="0.2557" stiffness="1.6978" springref="-0.1373" armature="0.01" />
      <geom name="obj_panel" type="box" material="obj_mat_panel" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.00875 0 0.1837" size="0.00875 0.30085 0.1837" />
      <geom name="handle_bar" type="cylinder" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" fromto="-0.0661 -0.1805 0.3193 -0.0661 0.1805 0.3193" size="0.0104" />
      <geom name="handle_post_0" type="cylinder" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" fromto="-0.0175 -0.1602 0.3193 -0.0661 -0.1602 0.3193" size="0.0065" />
      <geom name="handle_post_1" type="cylinder" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" fromto="-0.0175 0.1602 0.3193 -0.0661 0.1602 0.3193" size="0.0065" />
    </body>
  </worldbody>
</mujoco>
