<mujoco model="test_00_left_bar">
  <compiler angle="radian" autolimits="true" />
  <asset>
    <material name="obj_mat_body" rgba="0.35 0.36 0.38 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_panel" rgba="0.58 0.64 0.5 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_handle" rgba="0.72 0.72 0.74 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_plinth" rgba="0.21 0.216 0.228 1" specular="0.3" shininess="0.3" />
  </asset>
  <worldbody>
    <geom name="obj_carcass_left" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.15485 0.12455 0.76255" size="0.13715 0.009 0.29985" />
    <geom name="obj_carcass_right" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.15485 -0.12455 0.76255" size="0.13715 0.009 0.29985" />
    <geom name="obj_carcass_bottom" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.15485 0 0.4717" size="0.13715 0.11555 0.009" />
    <geom name="obj_carcass_top" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.15485 0 1.0534" size="0.13715 0.11555 0.009" />
    <geom name="obj_carcass_back" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.283 0 0.76255" size="0.009 0.11555 0.28185" />
    <geom name="obj_wall" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.307 0 0.7062" size="0.015 0.48355 0.7062" />
    <body name="obj_part" pos="0.0147 0.13355 0.76255">
      <inertial pos="-0.016827 -0.150125 0.000009" mass="1.1711" fullinertia="0.038575 0.031873 0.007755 -0.000854 0 0.000001" />
      <joint name="obj_joint" type="hinge" pos="0 0 0" axis="0 0 -1" range="0 1.9781" damping="0.2973" frictionloss="0.6474" stiffness="0.3253" springref="-0.0901" armature="0.01" />
      <geom name="obj_panel" type="box" material="obj_mat_panel" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.00735 -0.13355 0" size="0.00735 0.13355 0.29985" />
      <geom name="handle_bar" type="cylinder" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" fromto="-0.0631 -0.22705 -0.17925 -0.0631 -0.22705 0.17935" size="0.01045" />
      <geom name="handle_post_0" type="cylinder" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" fromto="-0.0147 -0.22705 -0.15235 -0.0631 -0.22705 -0.15235" size="0.0065" />
      <geom name="handle_post_1" type="cylinder" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" fromto="-0.0147 -0.22705 0.15245 -0.0631 -0.22705 0.15245" size="0.0065" />
    </body>
  </worldbody>
</mujoco>
