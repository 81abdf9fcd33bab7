<mujoco model="train_17_left_knob">
  <compiler angle="radian" autolimits="true" />
  <asset>
    <material name="obj_mat_body" rgba="0.76 0.6 0.42 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_panel" rgba="0.95 0.95 0.93 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_handle" rgba="0.72 0.72 0.74 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_plinth" rgba="0.456 0.36 0.252 1" specular="0.3" shininess="0.3" />
  </asset>
  <worldbody>
    <geom name="obj_carcass_left" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.22155 0.21395 0.69525" size="0.19705 0.009 0.23495" />
    <geom name="obj_carcass_right" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.22155 -0.21395 0.69525" size="0.19705 0.009 0.23495" />
    <geom name="obj_carcass_bottom" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.22155 0 0.4693" size="0.19705 0.20495 0.009" />
    <geom name="obj_carcass_top" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.22155 0 0.9212" size="0.19705 0.20495 0.009" />
    <geom name="obj_carcass_back" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.4096 0 0.69525" size="0.009 0.20495 0.21695" />
    <geom name="obj_wall" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.4336 0 0.7" size="0.015 0.57295 0.7" />
    <body name="obj_part" pos="0.0215 0.22295 0.69525">
      <inertial pos="-0.012707 -0.230064 -0.006692" mass="1.2167" fullinertia="0.043515 0.022904 0.020932 -0.000395 -0.000372 -0.001352" />
      <joint name="obj_joint" type="hinge" pos="0 0 0" axis="0 0 -1" range="0 1.7062" damping="0.2418" frictionloss="0.7027" stiffness="0.4024" springref="-0.0256" armature="0.01" />
      <geom name="obj_panel" type="box" material="obj_mat_panel" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.01075 -0.22295 0" size="0.01075 0.22295 0.23495" />
      <geom name="handle_stem" type="cylinder" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" fromto="-0.0215 -0.39605 -0.16285 -0.0561 -0.39605 -0.16285" size="0.006" />
      <geom name="handle_head" type="cylinder" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" fromto="-0.0561 -0.39605 -0.16285 -0.0717 -0.39605 -0.16285" size="0.0168" />
    </body>
  </worldbody>
</mujoco>
