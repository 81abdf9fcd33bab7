<mujoco model="train_02_left_knob">
  <compiler angle="radian" autolimits="true" />
  <asset>
    <material name="obj_mat_body" rgba="0.55 0.38 0.24 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_panel" rgba="0.86 0.8 0.7 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_handle" rgba="0.72 0.56 0.25 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_plinth" rgba="0.33 0.228 0.144 1" specular="0.3" shininess="0.3" />
  </asset>
  <worldbody>
    <geom name="obj_carcass_left" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.18325 0.21575 0.3636" size="0.16195 0.009 0.2834" />
    <geom name="obj_carcass_right" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.18325 -0.21575 0.3636" size="0.16195 0.009 0.2834" />
    <geom name="obj_carcass_bottom" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.18325 0 0.0892" size="0.16195 0.20675 0.009" />
    <geom name="obj_carcass_top" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.18325 0 0.638" size="0.16195 0.20675 0.009" />
    <geom name="obj_carcass_back" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.3362 0 0.3636" size="0.009 0.20675 0.2654" />
    <geom name="obj_plinth" type="box" material="obj_mat_plinth" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.19825 0 0.0401" size="0.12695 0.20475 0.0401" />
    <body name="obj_part" pos="0.0183 0.22475 0.3636">
      <inertial pos="-0.010338 -0.229493 0.000003" mass="1.8323" fullinertia="0.079202 0.047867 0.03163 -0.000368 0 0.000001" />
      <joint name="obj_joint" type="hinge" pos="0 0 0" axis="0 0 -1" range="0 1.4936" damping="0.1491" frictionloss="0.3192" stiffness="0.4949" springref="-0.0202" armature="0.01" />
      <geom name="obj_panel" type="box" material="obj_mat_panel" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.00915 -0.22475 0" size="0.00915 0.22475 0.2834" />
      <geom name="handle_stem" type="cylinder" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" fromto="-0.0183 -0.39855 0.0001 -0.04925 -0.39855 0.0001" size="0.006" />
      <geom name="handle_head" type="cylinder" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" fromto="-0.04925 -0.39855 0.0001 -0.06495 -0.39855 0.0001" size="0.0174" />
    </body>
  </worldbody>
</mujoco>
