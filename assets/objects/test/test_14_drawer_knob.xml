<mujoco model="test_14_drawer_knob">
  <compiler angle="radian" autolimits="true" />
  <asset>
    <material name="obj_mat_body" rgba="0.76 0.6 0.42 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_panel" rgba="0.58 0.64 0.5 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_handle" rgba="0.72 0.72 0.74 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_plinth" rgba="0.456 0.36 0.252 1" specular="0.3" shininess="0.3" />
  </asset>
  <worldbody>
    <geom name="obj_carcass_left" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.23825 0.30855 0.553" size="0.21555 0.009 0.4679" />
    <geom name="obj_carcass_right" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.23825 -0.30855 0.553" size="0.21555 0.009 0.4679" />
    <geom name="obj_carcass_bottom" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.23825 0 0.0941" size="0.21555 0.29955 0.009" />
    <geom name="obj_carcass_top" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.23825 0 1.0119" size="0.21555 0.29955 0.009" />
    <geom name="obj_carcass_back" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.4448 0 0.553" size="0.009 0.29955 0.4499" />
    <geom name="obj_divider_low" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.22925 0 0.2035" size="0.20655 0.29955 0.009" />
    <geom name="obj_divider_high" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.22925 0 0.3957" size="0.20655 0.29955 0.009" />
    <geom name="obj_face_left" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.00985 0.2959 0.553" size="0.00985 0.02165 0.4679" />
    <geom name="obj_face_right" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.00985 -0.2959 0.553" size="0.00985 0.02165 0.4679" />
    <geom name="obj_face_low" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.00985 0 0.1413" size="0.00985 0.27425 0.0562" />
    <geom name="obj_face_high" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.00985 0 0.7113" size="0.00985 0.27425 0.3096" />
    <geom name="obj_plinth" type="box" material="obj_mat_plinth" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.25325 0 0.04255" size="0.18055 0.29755 0.04255" />
    <body name="obj_part" pos="0.0197 0 0.2996">
      <inertial pos="0.146138 -0.002868 -0.022055" mass="1.5235" fullinertia="0.054677 0.04326 0.087691 -0.000923 0.002384 0.00037" />
      <joint name="obj_joint" type="slide" pos="0 0 0" axis="-1 0 0" range="0 0.3047" damping="2.0574" frictionloss="1.6075" stiffness="2.9502" springref="-0.0142" armature="0.05" />
      <geom name="obj_panel" type="box" material="obj_mat_panel" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.00985 0 0" size="0.00985 0.27125 0.0991" />
      <geom name="obj_tray_bottom" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.19805 0 -0.0781" size="0.19805 0.27125 0.005" />
      <geom name="obj_tray_left" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.19805 0.26625 0.005" size="0.19805 0.005 0.0781" />
      <geom name="obj_tray_right" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.19805 -0.26625 0.005" size="0.19805 0.005 0.0781" />
      <geom name="obj_tray_back" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.3911 0 0.005" size="0.005 0.26125 0.0781" />
      <geom name="handle_stem" type="cylinder" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" fromto="-0.0197 -0.0874 0.0626 -0.0606 -0.0874 0.0626" size="0.006" />
      <geom name="handle_head" type="cylinder" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" fromto="-0.0606 -0.0874 0.0626 -0.0784 -0.0874 0.0626" size="0.02155" />
    </body>
  </worldbody>
</mujoco>
