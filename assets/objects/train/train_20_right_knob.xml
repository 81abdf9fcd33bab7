<mujoco model="train_20_right_knob">
  <compiler angle="radian" autolimits="true" />
  <asset>
    <material name="obj_mat_body" rgba="0.55 0.38 0.24 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_panel" rgba="0.5 0.3 0.28 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_handle" rgba="0.72 0.72 0.74 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_plinth" rgba="0.33 0.228 0.144 1" specular="0.3" shininess="0.3" />
  </asset>
  <worldbody>
    <geom name="obj_carcass_left" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.22685 0.14855 0.39635" size="0.20435 0.009 0.33105" />
    <geom name="obj_carcass_right" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.22685 -0.14855 0.39635" size="0.20435 0.009 0.33105" />
    <geom name="obj_carcass_bottom" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.22685 0 0.0743" size="0.20435 0.13955 0.009" />
    <geom name="obj_carcass_top" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.22685 0 0.7184" size="0.20435 0.13955 0.009" />
    <geom name="obj_carcass_back" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.4222 0 0.39635" size="0.009 0.13955 0.31305" />
    <geom name="obj_plinth" type="box" material="obj_mat_plinth" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.24185 0 0.03265" size="0.16935 0.13755 0.03265" />
    <body name="obj_part" pos="0.0195 -0.15755 0.39635">
      <inertial pos="-0.01116 0.160966 0.000002" mass="1.6512" fullinertia="0.072368 0.058661 0.014032 0.000255 0 0" />
      <joint name="obj_joint" type="hinge" pos="0 0 0" axis="0 0 1" range="0 1.6447" damping="0.2656" frictionloss="0.7393" stiffness="0.4432" springref="-0.0785" armature="0.01" />
      <geom name="obj_panel" type="box" material="obj_mat_panel" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.00975 0.15755 0" size="0.00975 0.15755 0.33105" />
      <geom name="handle_stem" type="cylinder" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" fromto="-0.0195 0.27035 0.00005 -0.05375 0.27035 0.00005" size="0.006" />
      <geom name="handle_head" type="cylinder" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" fromto="-0.05375 0.27035 0.00005 -0.06925 0.27035 0.00005" size="0.0174" />
    </body>
  </worldbody>
</mujoco>
