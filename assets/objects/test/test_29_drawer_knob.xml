<mujoco model="test_29_drawer_knob">
  <compiler angle="radian" autolimits="true" />
  <asset>
    <material name="obj_mat_body" rgba="0.35 0.36 0.38 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_panel" rgba="0.95 0.95 0.93 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_handle" rgba="0.72 0.72 0.74 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_plinth" rgba="0.21 0.216 0.228 1" specular="0.3" shininess="0.3" />
  </asset>
  <worldbody>
    <geom name="obj_carcass_left" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.1786 0.34875 0.4789" size="0.1606 0.009 0.4287" />
    <geom name="obj_carcass_right" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.1786 -0.34875 0.4789" size="0.1606 0.009 0.4287" />
    <geom name="obj_carcass_bottom" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.1786 0 0.0592" size="0.1606 0.33975 0.009" />
    <geom name="obj_carcass_top" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.1786 0 0.8986" size="0.1606 0.33975 0.009" />
    <geom name="obj_carcass_back" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.3302 0 0.4789" size="0.009 0.33975 0.4107" />
    <geom name="obj_divider_low" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.1696 0 0.5603" size="0.1516 0.33975 0.009" />
    <geom name="obj_divider_high" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.1696 0 0.8253" size="0.1516 0.33975 0.009" />
    <geom name="obj_face_left" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.0075 0.3407 0.4789" size="0.0075 0.01705 0.4287" />
    <geom name="obj_face_right" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.0075 -0.3407 0.4789" size="0.0075 0.01705 0.4287" />
    <geom name="obj_face_low" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.0075 0 0.30225" size="0.0075 0.32365 0.25205" />
    <geom name="obj_face_high" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.0075 0 0.86945" size="0.0075 0.32365 0.03815" />
    <geom name="obj_plinth" type="box" material="obj_mat_plinth" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.1936 0 0.0251" size="0.1256 0.33775 0.0251" />
    <body name="obj_part" pos="0.015 0 0.6928">
      <inertial pos="0.109441 0 -0.026313" mass="1.2859" fullinertia="0.064683 0.026999 0.075525 0 0.000971 0" />
      <joint name="obj_joint" type="slide" pos="0 0 0" axis="-1 0 0" range="0 0.2012" damping="3.8212" frictionloss="2.6193" stiffness="1.9098" springref="-0.0105" armature="0.05" />
      <geom name="obj_panel" type="box" material="obj_mat_panel" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.0075 0 0" size="0.0075 0.32065 0.1355" />
      <geom name="obj_tray_bottom" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.1431 0 -0.1145" size="0.1431 0.32065 0.005" />
      <geom name="obj_tray_left" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.1431 0.31565 0.005" size="0.1431 0.005 0.1145" />
      <geom name="obj_tray_right" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.1431 -0.31565 0.005" size="0.1431 0.005 0.1145" />
      <geom name="obj_tray_back" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.2812 0 0.005" size="0.005 0.31065 0.1145" />
      <geom name="handle_stem" type="cylinder" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" fromto="-0.015 0 0.0001 -0.04505 0 0.0001" size="0.006" />
      <geom name="handle_head" type="cylinder" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" fromto="-0.04505 0 0.0001 -0.05735 0 0.0001" size="0.0189" />
    </body>
  </worldbody>
</mujoco>
