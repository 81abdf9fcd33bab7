<mujoco model="train_32_left_knob">
  <compiler angle="radian" autolimits="true" />
  <asset>
    <material name="obj_mat_body" rgba="0.35 0.36 0.38 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_panel" rgba="0.86 0.8 0.7 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_handle" rgba="0.15 0.15 0.16 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_plinth" rgba="0.21 0.216 0.228 1" specular="0.3" shininess="0.3" />
  </asset>
  <worldbody>
    <geom name="obj_carcass_left" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.19915 0.24065 0.4281" size="0.17485 0.009 0.332" />
    <geom name="obj_carcass_right" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.19915 -0.24065 0.4281" size="0.17485 0.009 0.332" />
    <geom name="obj_carcass_bottom" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.19915 0 0.1051" size="0.17485 0.23165 0.009" />
    <geom name="obj_carcass_top" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.19915 0 0.7511" size="0.17485 0.23165 0.009" />
    <geom name="obj_carcass_back" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.365 0 0.4281" size="0.009 0.23165 0.314" />
    <geom name="obj_plinth" type="box" material="obj_mat_plinth" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.21415 0 0.04805" size="0.13985 0.22965 0.04805" />
    <body name="obj_part" pos="0.0213 0.24965 0.4281">
      <inertial pos="-0.012146 -0.256174 0" mass="1.5396" fullinertia="0.087639 0.0549 0.033069 -0.000448 0 0" />
      <joint name="obj_joint" type="hinge" pos="0 0 0" axis="0 0 -1" range="0 1.4171" damping="0.3816" frictionloss="0.6109" stiffness="0.2397" springref="-0.0537" armature="0.01" />
      <geom name="obj_panel" type="box" material="obj_mat_panel" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.01065 -0.24965 0" size="0.01065 0.24965 0.332" />
      <geom name="handle_stem" type="cylinder" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" fromto="-0.0213 -0.45055 0 -0.054 -0.45055 0" size="0.006" />
      <geom name="handle_head" type="cylinder" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" fromto="-0.054 -0.45055 0 -0.068 -0.45055 0" size="0.01935" />
    </body>
  </worldbody>
</mujoco>
