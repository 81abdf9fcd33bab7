<mujoco model="test_11_down_knob">
  <compiler angle="radian" autolimits="true" />
  <asset>
    <material name="obj_mat_body" rgba="0.8 0.74 0.62 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_panel" rgba="0.86 0.8 0.7 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_handle" rgba="0.15 0.15 0.16 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_plinth" rgba="0.48 0.444 0.372 1" specular="0.3" shininess="0.3" />
  </asset>
  <worldbody>
    <geom name="obj_carcass_left" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.1685 0.3508 0.4387" size="0.1422 0.009 0.2191" />
    <geom name="obj_carcass_right" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.1685 -0.3508 0.4387" size="0.1422 0.009 0.2191" />
    <geom name="obj_carcass_bottom" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.1685 0 0.2286" size="0.1422 0.3418 0.009" />
    <geom name="obj_carcass_top" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.1685 0 0.6488" size="0.1422 0.3418 0.009" />
    <geom name="obj_carcass_back" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.3017 0 0.4387" size="0.009 0.3418 0.2011" />
    <geom name="obj_plinth" type="box" material="obj_mat_plinth" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.1835 0 0.1098" size="0.1072 0.3398 0.1098" />
    <body name="obj_part" pos="0.0233 0 0.2196">
      <inertial pos="-0.014078 0.006854 0.223797" mass="1.0294" fullinertia="0.059335 0.016292 0.043385 0.000335 0.00023 -0.000649" />
      <joint name="obj_joint" type="hinge" pos="0 0 0" axis="0 -1 0" range="0 1.1847" damping="0.2025" frictionloss="0.384" stiffness="2.8757" springref="-0.0907" armature="0.01" />
      <geom name="obj_panel" type="box" material="obj_mat_panel" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.01165 0 0.2191" size="0.01165 0.3598 0.2191" />
      <geom name="handle_stem" type="cylinder" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" fromto="-0.0233 0.1411 0.3158 -0.0596 0.1411 0.3158" size="0.006" />
      <geom name="handle_head" type="cylinder" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" fromto="-0.0596 0.1411 0.3158 -0.0748 0.1411 0.3158" size="0.01765" />
    </body>
  </worldbody>
</mujoco>
