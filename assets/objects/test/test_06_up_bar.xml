<mujoco model="test_06_up_bar">
  <compiler angle="radian" autolimits="true" />
  <asset>
    <material name="obj_mat_body" rgba="0.8 0.74 0.62 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_panel" rgba="0.36 0.46 0.58 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_handle" rgba="0.72 0.72 0.74 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_plinth" rgba="0.48 0.444 0.372 1" specular="0.3" shininess="0.3" />
  </asset>
  <worldbody>
    <geom name="obj_carcass_left" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.2763 0.3632 0.80035" size="0.2495 0.009 0.23735" />
    <geom name="obj_carcass_right" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.2763 -0.3632 0.80035" size="0.2495 0.009 0.23735" />
    <geom name="obj_carcass_bottom" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.2763 0 0.572" size="0.2495 0.3542 0.009" />
    <geom name="obj_carcass_top" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.2763 0 1.0287" size="0.2495 0.3542 0.009" />
    <geom name="obj_carcass_back" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.5168 0 0.80035" size="0.009 0.3542 0.21935" />
    <geom name="obj_wall" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.5408 0 0.7" size="0.015 0.7222 0.7" />
    <body name="obj_part" pos="0.0238 0 1.0377">
      <inertial pos="-0.022712 0 -0.276636" mass="0.8339" fullinertia="0.049045 0.017947 0.03196 0 -0.001386 0" />
      <joint name="obj_joint" type="hinge" pos="0 0 0" axis="0 1 0" range="0 1.1093" damping="0.1381" frictionloss="0.2916" stiffness="0.2302" springref="-0.0189" armature="0.01" />
      <geom name="obj_panel" type="box" material="obj_mat_panel" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.0119 0 -0.23735" size="0.0119 0.3722 0.23735" />
      <geom name="handle_bar" type="cylinder" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" fromto="-0.0679 -0.1162 -0.4304 -0.0679 0.1162 -0.4304" size="0.01035" />
      <geom name="handle_post_0" type="cylinder" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" fromto="-0.0238 -0.0935 -0.4304 -0.0679 -0.0935 -0.4304" size="0.0065" />
      <geom name="handle_post_1" type="cylinder" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" fromto="-0.0238 0.0935 -0.4304 -0.0679 0.0935 -0.4304" size="0.0065" />
    </body>
  </worldbody>
</mujoco>
