<mujoco model="test_20_right_knob">
  <compiler angle="radian" autolimits="true" />
  <asset>
    <material name="obj_mat_body" rgba="0.55 0.38 0.24 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_panel" rgba="0.58 0.64 0.5 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_handle" rgba="0.72 0.72 0.74 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_plinth" rgba="0.33 0.228 0.144 1" specular="0.3" shininess="0.3" />
  </asset>
  <worldbody>
    <geom name="obj_carcass_left" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.2195 0.2281 0.3808" size="0.1973 0.009 0.2927" />
    <geom name="obj_carcass_right" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.2195 -0.2281 0.3808" size="0.1973 0.009 0.2927" />
    <geom name="obj_carcass_bottom" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.2195 0 0.0971" size="0.1973 0.2191 0.009" />
    <geom name="obj_carcass_top" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.2195 0 0.6645" size="0.1973 0.2191 0.009" />
    <geom name="obj_carcass_back" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.4078 0 0.3808" size="0.009 0.2191 0.2747" />
    <geom name="obj_plinth" type="box" material="obj_mat_plinth" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.2345 0 0.04405" size="0.1623 0.2171 0.04405" />
    <body name="obj_part" pos="0.0192 -0.2371 0.3808">
      <inertial pos="-0.01079 0.240645 0.004691" mass="2.2385" fullinertia="0.106912 0.064875 0.042461 0.000413 0.000547 -0.001629" />
      <joint name="obj_joint" type="hinge" pos="0 0 0" axis="0 0 1" range="0 1.6885" damping="0.212" frictionloss="0.8073" stiffness="0.1145" springref="-0.0979" armature="0.01" />
      <geom name="obj_panel" type="box" material="obj_mat_panel" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.0096 0.2371 0" size="0.0096 0.2371 0.2927" />
      <geom name="handle_stem" type="cylinder" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" fromto="-0.0192 0.3958 0.21 -0.0577 0.3958 0.21" size="0.006" />
      <geom name="handle_head" type="cylinder" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" fromto="-0.0577 0.3958 0.21 -0.0751 0.3958 0.21" size="0.02355" />
    </body>
  </worldbody>
</mujoco>
