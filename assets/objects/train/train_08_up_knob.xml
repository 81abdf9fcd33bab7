<mujoco model="train_08_up_knob">
  <compiler angle="radian" autolimits="true" />
  <asset>
    <material name="obj_mat_body" rgba="0.55 0.38 0.24 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_panel" rgba="0.7 0.52 0.34 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_handle" rgba="0.72 0.72 0.74 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_plinth" rgba="0.33 0.228 0.144 1" specular="0.3" shininess="0.3" />
  </asset>
  <worldbody>
    <geom name="obj_carcass_left" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.2438 0.31295 0.7732" size="0.2238 0.009 0.1552" />
    <geom name="obj_carcass_right" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.2438 -0.31295 0.7732" size="0.2238 0.009 0.1552" />
    <geom name="obj_carcass_bottom" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.2438 0 0.627" size="0.2238 0.30395 0.009" />
    <geom name="obj_carcass_top" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.2438 0 0.9194" size="0.2238 0.30395 0.009" />
    <geom name="obj_carcass_back" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.4586 0 0.7732" size="0.009 0.30395 0.1372" />
    <geom name="obj_wall" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.4826 0 0.7" size="0.015 0.67195 0.7" />
    <body name="obj_part" pos="0.017 0 0.9284">
      <inertial pos="-0.011102 0 -0.161512" mass="0.7953" fullinertia="0.032215 0.006565 0.025859 0 -0.000195 0" />
      <joint name="obj_joint" type="hinge" pos="0 0 0" axis="0 1 0" range="0 1.6221" damping="0.1629" frictionloss="0.3908" stiffness="0.2156" springref="-0.0207" armature="0.01" />
      <geom name="obj_panel" type="box" material="obj_mat_panel" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.0085 0 -0.1552" size="0.0085 0.32195 0.1552" />
      <geom name="handle_stem" type="cylinder" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" fromto="-0.017 0 -0.2556 -0.04915 0 -0.2556" size="0.006" />
      <geom name="handle_head" type="cylinder" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" fromto="-0.04915 0 -0.2556 -0.06125 0 -0.2556" size="0.0174" />
    </body>
  </worldbody>
</mujoco>
