<mujoco model="test_17_left_knob">
  <compiler angle="radian" autolimits="true" />
  <asset>
    <material name="obj_mat_body" rgba="0.76 0.6 0.42 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_panel" rgba="0.86 0.8 0.7 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_handle" rgba="0.15 0.15 0.16 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_plinth" rgba="0.456 0.36 0.252 1" specular="0.3" shininess="0.3" />
  </asset>
  <worldbody>
    <geom name="obj_carcass_left" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.17775 0.1841 0.76765" size="0.15855 0.009 0.23855" />
    <geom name="obj_carcass_right" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.17775 -0.1841 0.76765" size="0.15855 0.009 0.23855" />
    <geom name="obj_carcass_bottom" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.17775 0 0.5381" size="0.15855 0.1751 0.009" />
    <geom name="obj_carcass_top" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.17775 0 0.9972" size="0.15855 0.1751 0.009" />
    <geom name="obj_carcass_back" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.3273 0 0.76765" size="0.009 0.1751 0.22055" />
    <geom name="obj_wall" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.3513 0 0.7" size="0.015 0.5431 0.7" />
    <body name="obj_part" pos="0.0162 0.1931 0.76765">
      <inertial pos="-0.009538 -0.197676 -0.004933" mass="1.3963" fullinertia="0.04398 0.026569 0.017637 -0.000247 -0.000267 -0.000849" />
      <joint name="obj_joint" type="hinge" pos="0 0 0" axis="0 0 -1" range="0 1.6654" damping="0.1049" frictionloss="0.4972" stiffness="0.2294" springref="-0.0227" armature="0.01" />
      <geom name="obj_panel" type="box" material="obj_mat_panel" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.0081 -0.1931 0" size="0.0081 0.1931 0.23855" />
      <geom name="handle_stem" type="cylinder" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" fromto="-0.0162 -0.3209 -0.13775 -0.04655 -0.3209 -0.13775" size="0.006" />
      <geom name="handle_head" type="cylinder" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" fromto="-0.04655 -0.3209 -0.13775 -0.06065 -0.3209 -0.13775" size="0.01565" />
    </body>
  </worldbody>
</mujoco>
