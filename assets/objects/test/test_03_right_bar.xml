<mujoco model="test_03_right_bar">
  <compiler angle="radian" autolimits="true" />
  <asset>
    <material name="obj_mat_body" rgba="0.76 0.6 0.42 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_panel" rgba="0.7 0.52 0.34 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_handle" rgba="0.72 0.72 0.74 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_plinth" rgba="0.456 0.36 0.252 1" specular="0.3" shininess="0.3" />
  </asset>
  <worldbody>
    <geom name="obj_carcass_left" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.2358 0.1914 0.35375" size="0.2144 0.009 0.26845" />
    <geom name="obj_carcass_right" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.2358 -0.1914 0.35375" size="0.2144 0.009 0.26845" />
    <geom name="obj_carcass_bottom" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.2358 0 0.0943" size="0.2144 0.1824 0.009" />
    <geom name="obj_carcass_top" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.2358 0 0.6132" size="0.2144 0.1824 0.009" />
    <geom name="obj_carcass_back" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.4412 0 0.35375" size="0.009 0.1824 0.25045" />
    <geom name="obj_plinth" type="box" material="obj_mat_plinth" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.2508 0 0.04265" size="0.1794 0.1804 0.04265" />
    <body name="obj_part" pos="0.0184 -0.2004 0.35375">
      <inertial pos="-0.014024 0.215299 -0.000005" mass="1.9609" fullinertia="0.071762 0.044705 0.028007 0.001265 0 0.000001" />
      <joint name="obj_joint" type="hinge" pos="0 0 0" axis="0 0 1" range="0 1.7574" damping="0.1365" frictionloss="0.3255" stiffness="0.0684" springref="-0.0894" armature="0.01" />
      <geom name="obj_panel" type="box" material="obj_mat_panel" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.0092 0.2004 0" size="0.0092 0.2004 0.26845" />
      <geom name="handle_bar" type="cylinder" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" fromto="-0.0589 0.349 -0.1611 -0.0589 0.349 0.161" size="0.0112" />
      <geom name="handle_post_0" type="cylinder" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" fromto="-0.0184 0.349 -0.1354 -0.0589 0.349 -0.1354" size="0.0065" />
      <geom name="handle_post_1" type="cylinder" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" fromto="-0.0184 0.349 0.1353 -0.0589 0.349 0.1353" size="0.0065" />
    </body>
  </worldbody>
</mujoco>
