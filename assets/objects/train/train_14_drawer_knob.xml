<mujoco model="train_14_drawer_knob">
  <compiler angle="radian" autolimits="true" />
  <asset>
    <material name="obj_mat_body" rgba="0.8 0.74 0.62 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_panel" rgba="0.86 0.8 0.7 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_handle" rgba="0.72 0.72 0.74 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_plinth" rgba="0.48 0.444 0.372 1" specular="0.3" shininess="0.3" />
  </asset>
  <worldbody>
    <geom name="obj_carcass_left" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.27105 0.2662 0.50855" size="0.24945 0.009 0.43295" />
    <geom name="obj_carcass_right" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.27105 -0.2662 0.50855" size="0.24945 0.009 0.43295" />
    <geom name="obj_carcass_bottom" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.27105 0 0.0846" size="0.24945 0.2572 0.009" />
    <geom name="obj_carcass_top" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.27105 0 0.9325" size="0.24945 0.2572 0.009" />
    <geom name="obj_carcass_back" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.5115 0 0.50855" size="0.009 0.2572 0.41495" />
    <geom name="obj_divider_low" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.26205 0 0.5577" size="0.24045 0.2572 0.009" />
    <geom name="obj_divider_high" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.26205 0 0.7795" size="0.24045 0.2572 0.009" />
    <geom name="obj_face_left" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.0093 0.2632 0.50855" size="0.0093 0.012 0.43295" />
    <geom name="obj_face_right" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.0093 -0.2632 0.50855" size="0.0093 0.012 0.43295" />
    <geom name="obj_face_low" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.0093 0 0.31365" size="0.0093 0.2512 0.23805" />
    <geom name="obj_face_high" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.0093 0 0.8635" size="0.0093 0.2512 0.078" />
    <geom name="obj_plinth" type="box" material="obj_mat_plinth" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.28605 0 0.0378" size="0.21445 0.2552 0.0378" />
    <body name="obj_part" pos="0.0186 0 0.6686">
      <inertial pos="0.180583 0 -0.027734" mass="1.5871" fullinertia="0.052638 0.059387 0.098433 0 0.002041 0" />
      <joint name="obj_joint" type="slide" pos="0 0 0" axis="-1 0 0" range="0 0.264" damping="5.8014" frictionloss="2.8081" stiffness="3.4983" springref="-0.02" armature="0.05" />
      <geom name="obj_panel" type="box" material="obj_mat_panel" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.0093 0 0" size="0.0093 0.2482 0.1139" />
      <geom name="obj_tray_bottom" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.23195 0 -0.0929" size="0.23195 0.2482 0.005" />
      <geom name="obj_tray_left" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.23195 0.2432 0.005" size="0.23195 0.005 0.0929" />
      <geom name="obj_tray_right" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.23195 -0.2432 0.005" size="0.23195 0.005 0.0929" />
      <geom name="obj_tray_back" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.4589 0 0.005" size="0.005 0.2382 0.0929" />
      <geom name="handle_stem" type="cylinder" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" fromto="-0.0186 0 0 -0.052 0 0" size="0.006" />
      <geom name="handle_head" type="cylinder" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" fromto="-0.052 0 0 -0.0666 0 0" size="0.02005" />
    </body>
  </worldbody>
</mujoco>
