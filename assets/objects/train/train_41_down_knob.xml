<mujoco model="train_41_down_knob">
  <compiler angle="radian" autolimits="true" />
  <asset>
    <material name="obj_mat_body" rgba="0.9 0.88 0.84 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_panel" rgba="0.58 0.64 0.5 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_handle" rgba="0.15 0.15 0.16 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_plinth" rgba="0.54 0.528 0.504 1" specular="0.3" shininess="0.3" />
  </asset>
  <worldbody>
    <geom name="obj_carcass_left" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.20765 0.25125 0.65205" size="0.18325 0.009 0.20185" />
    <geom name="obj_carcass_right" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.20765 -0.25125 0.65205" size="0.18325 0.009 0.20185" />
    <geom name="obj_carcass_bottom" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.20765 0 0.4592" size="0.18325 0.24225 0.009" />
    <geom name="obj_carcass_top" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.20765 0 0.8449" size="0.18325 0.24225 0.009" />
    <geom name="obj_carcass_back" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.3819 0 0.65205" size="0.009 0.24225 0.18385" />
    <geom name="obj_wall" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.4059 0 0.7" size="0.015 0.61025 0.7" />
    <body name="obj_part" pos="0.0214 0 0.4502">
      <inertial pos="-0.013087 0 0.209244" mass="0.9471" fullinertia="0.033377 0.013254 0.020395 0 0.0003 0" />
      <joint name="obj_joint" type="hinge" pos="0 0 0" axis="0 -1 0" range="0 1.4599" damping="0.1522" frictionloss="0.2659" stiffness="2.6345" springref="-0.1121" armature="0.01" />
      <geom name="obj_panel" type="box" material="obj_mat_panel" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.0107 0 0.20185" size="0.0107 0.26025 0.20185" />
      <geom name="handle_stem" type="cylinder" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" fromto="-0.0214 0 0.3419 -0.0518 0 0.3419" size="0.006" />
      <geom name="handle_head" type="cylinder" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" fromto="-0.0518 0 0.3419 -0.0674 0 0.3419" size="0.0192" />
    </body>
  </worldbody>
</mujoco>
