<mujoco model="test_23_up_knob">
  <compiler angle="radian" autolimits="true" />
  <asset>
    <material name="obj_mat_body" rgba="0.55 0.38 0.24 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_panel" rgba="0.86 0.8 0.7 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_handle" rgba="0.72 0.56 0.25 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_plinth" rgba="0.33 0.228 0.144 1" specular="0.3" shininess="0.3" />
  </asset>
  <worldbody>
    <geom name="obj_carcass_left" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.28585 0.17315 0.7901" size="0.25965 0.009 0.2263" />
    <geom name="obj_carcass_right" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.28585 -0.17315 0.7901" size="0.25965 0.009 0.2263" />
    <geom name="obj_carcass_bottom" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.28585 0 0.5728" size="0.25965 0.16415 0.009" />
    <geom name="obj_carcass_top" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.28585 0 1.0074" size="0.25965 0.16415 0.009" />
    <geom name="obj_carcass_back" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.5365 0 0.7901" size="0.009 0.16415 0.2083" />
    <geom name="obj_wall" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.5605 0 0.7" size="0.015 0.53215 0.7" />
    <body name="obj_part" pos="0.0232 0 1.0164">
      <inertial pos="-0.015314 0 -0.237186" mass="0.7349" fullinertia="0.020473 0.01307 0.00776 0 -0.000407 0" />
      <joint name="obj_joint" type="hinge" pos="0 0 0" axis="0 1 0" range="0 1.8294" damping="0.2499" frictionloss="0.1758" stiffness="0.1611" springref="-0.0466" armature="0.01" />
      <geom name="obj_panel" type="box" material="obj_mat_panel" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.0116 0 -0.2263" size="0.0116 0.18215 0.2263" />
      <geom name="handle_stem" type="cylinder" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" fromto="-0.0232 0 -0.3863 -0.06685 0 -0.3863" size="0.006" />
      <geom name="handle_head" type="cylinder" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" fromto="-0.06685 0 -0.3863 -0.07735 0 -0.3863" size="0.02315" />
    </body>
  </worldbody>
</mujoco>
