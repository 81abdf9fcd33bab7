<mujoco model="test_02_left_knob">
  <compiler angle="radian" autolimits="true" />
  <asset>
    <material name="obj_mat_body" rgba="0.62 0.7 0.66 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_panel" rgba="0.36 0.46 0.58 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_handle" rgba="0.72 0.72 0.74 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_plinth" rgba="0.372 0.42 0.396 1" specular="0.3" shininess="0.3" />
  </asset>
  <worldbody>
    <geom name="obj_carcass_left" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.20865 0.16055 0.68605" size="0.18695 0.009 0.19155" />
    <geom name="obj_carcass_right" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.20865 -0.16055 0.68605" size="0.18695 0.009 0.19155" />
    <geom name="obj_carcass_bottom" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.20865 0 0.5035" size="0.18695 0.15155 0.009" />
    <geom name="obj_carcass_top" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.20865 0 0.8686" size="0.18695 0.15155 0.009" />
    <geom name="obj_carcass_back" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.3866 0 0.68605" size="0.009 0.15155 0.17355" />
    <geom name="obj_wall" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.4106 0 0.7" size="0.015 0.51955 0.7" />
    <body name="obj_part" pos="0.0187 0.16955 0.68605">
      <inertial pos="-0.011529 -0.175003 -0.000002" mass="1.0793" fullinertia="0.023125 0.012736 0.010671 -0.000264 0 0" />
      <joint name="obj_joint" type="hinge" pos="0 0 0" axis="0 0 -1" range="0 1.5839" damping="0.3177" frictionloss="0.8279" stiffness="0.0516" springref="-0.049" armature="0.01" />
      <geom name="obj_panel" type="box" material="obj_mat_panel" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.00935 -0.16955 0" size="0.00935 0.16955 0.19155" />
      <geom name="handle_stem" type="cylinder" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" fromto="-0.0187 -0.28725 -0.00005 -0.0537 -0.28725 -0.00005" size="0.006" />
      <geom name="handle_head" type="cylinder" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" fromto="-0.0537 -0.28725 -0.00005 -0.0675 -0.28725 -0.00005" size="0.0209" />
    </body>
  </worldbody>
</mujoco>
