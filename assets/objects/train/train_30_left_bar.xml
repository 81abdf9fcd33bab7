<mujoco model="train_30_left_bar">
  <compiler angle="radian" autolimits="true" />
  <asset>
    <material name="obj_mat_body" rgba="0.55 0.38 0.24 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_panel" rgba="0.95 0.95 0.93 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_handle" rgba="0.72 0.72 0.74 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_plinth" rgba="0.33 0.228 0.144 1" specular="0.3" shininess="0.3" />
  </asset>
  <worldbody>
    <geom name="obj_carcass_left" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.17455 0.2223 0.43065" size="0.15415 0.009 0.31125" />
    <geom name="obj_carcass_right" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.17455 -0.2223 0.43065" size="0.15415 0.009 0.31125" />
    <geom name="obj_carcass_bottom" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.17455 0 0.1284" size="0.15415 0.2133 0.009" />
    <geom name="obj_carcass_top" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.17455 0 0.7329" size="0.15415 0.2133 0.009" />
    <geom name="obj_carcass_back" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.3197 0 0.43065" size="0.009 0.2133 0.29325" />
    <geom name="obj_plinth" type="box" material="obj_mat_plinth" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.18955 0 0.0597" size="0.11915 0.2113 0.0597" />
    <body name="obj_part" pos="0.0174 0.2313 0.43065">
      <inertial pos="-0.013672 -0.247355 0.012709" mass="2.0419" fullinertia="0.102531 0.065143 0.038476 -0.001545 0.001223 0.003948" />
      <joint name="obj_joint" type="hinge" pos="0 0 0" axis="0 0 -1" range="0 1.5478" damping="0.1768" frictionloss="0.7751" stiffness="0.2175" springref="-0.0692" armature="0.01" />
      <geom name="obj_panel" type="box" material="obj_mat_panel" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.0087 -0.2313 0" size="0.0087 0.2313 0.31125" />
      <geom name="handle_bar" type="cylinder" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" fromto="-0.0632 -0.3995 -0.025 -0.0632 -0.3995 0.2913" size="0.0102" />
      <geom name="handle_post_0" type="cylinder" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" fromto="-0.0174 -0.3995 -0.0022 -0.0632 -0.3995 -0.0022" size="0.0065" />
      <geom name="handle_post_1" type="cylinder" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" fromto="-0.0174 -0.3995 0.2685 -0.0632 -0.3995 0.2685" size="0.0065" />
    </body>
  </worldbody>
</mujoco>
