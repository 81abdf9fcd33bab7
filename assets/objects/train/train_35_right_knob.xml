<mujoco model="train_35_right_knob">
  <compiler angle="radian" autolimits="true" />
  <asset>
    <material name="obj_mat_body" rgba="0.76 0.6 0.42 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_panel" rgba="0.7 0.52 0.34 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_handle" rgba="0.15 0.15 0.16 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_plinth" rgba="0.456 0.36 0.252 1" specular="0.3" shininess="0.3" />
  </asset>
  <worldbody>
    <geom name="obj_carcass_left" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.21975 0.21995 0.4577" size="0.19885 0.009 0.3665" />
    <geom name="obj_carcass_right" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.21975 -0.21995 0.4577" size="0.19885 0.009 0.3665" />
    <geom name="obj_carcass_bottom" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.21975 0 0.1002" size="0.19885 0.21095 0.009" />
    <geom name="obj_carcass_top" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.21975 0 0.8152" size="0.19885 0.21095 0.009" />
    <geom name="obj_carcass_back" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.4096 0 0.4577" size="0.009 0.21095 0.3485" />
    <geom name="obj_plinth" type="box" material="obj_mat_plinth" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.23475 0 0.0456" size="0.16385 0.20895 0.0456" />
    <body name="obj_part" pos="0.0179 -0.22895 0.4577">
      <inertial pos="-0.011057 0.237941 0" mass="1.0077" fullinertia="0.061181 0.043001 0.018415 0.000366 0 0" />
      <joint name="obj_joint" type="hinge" pos="0 0 0" axis="0 0 1" range="0 1.8365" damping="0.0645" frictionloss="0.8049" stiffness="0.2669" springref="-0.0505" armature="0.01" />
      <geom name="obj_panel" type="box" material="obj_mat_panel" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.00895 0.22895 0" size="0.00895 0.22895 0.3665" />
      <geom name="handle_stem" type="cylinder" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" fromto="-0.0179 0.41015 0 -0.0489 0.41015 0" size="0.006" />
      <geom name="handle_head" type="cylinder" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" fromto="-0.0489 0.41015 0 -0.0639 0.41015 0" size="0.0164" />
    </body>
  </worldbody>
</mujoco>
