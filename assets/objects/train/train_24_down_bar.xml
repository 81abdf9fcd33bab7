<mujoco model="train_24_down_bar">
  <compiler angle="radian" autolimits="true" />
  <asset>
    <material name="obj_mat_body" rgba="0.9 0.88 0.84 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_panel" rgba="0.95 0.95 0.93 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_handle" rgba="0.72 0.72 0.74 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_plinth" rgba="0.54 0.528 0.504 1" specular="0.3" shininess="0.3" />
  </asset>
  <worldbody>
    <geom name="obj_carcass_left" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.2373 0.22975 0.5518" size="0.2164 0.009 0.1659" />
    <geom name="obj_carcass_right" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.2373 -0.22975 0.5518" size="0.2164 0.009 0.1659" />
    <geom name="obj_carcass_bottom" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.2373 0 0.3949" size="0.2164 0.22075 0.009" />
    <geom name="obj_carcass_top" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.2373 0 0.7087" size="0.2164 0.22075 0.009" />
    <geom name="obj_carcass_back" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.4447 0 0.5518" size="0.009 0.22075 0.1479" />
    <geom name="obj_wall" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.4687 0 0.7" size="0.015 0.58875 0.7" />
    <body name="obj_part" pos="0.0179 0 0.3859">
      <inertial pos="-0.018322 0 0.186583" mass="1.0189" fullinertia="0.026814 0.010041 0.017657 0 0.000884 0" />
      <joint name="obj_joint" type="hinge" pos="0 0 0" axis="0 -1 0" range="0 1.4659" damping="0.1959" frictionloss="0.4042" stiffness="2.2101" springref="-0.1596" armature="0.01" />
      <geom name="obj_panel" type="box" material="obj_mat_panel" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.00895 0 0.1659" size="0.00895 0.23875 0.1659" />
      <geom name="handle_bar" type="cylinder" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" fromto="-0.0629 -0.14325 0.2792 -0.0629 0.14325 0.2792" size="0.01005" />
      <geom name="handle_post_0" type="cylinder" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" fromto="-0.0179 -0.11065 0.2792 -0.0629 -0.11065 0.2792" size="0.0065" />
      <geom name="handle_post_1" type="cylinder" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" fromto="-0.0179 0.11065 0.2792 -0.0629 0.11065 0.2792" size="0.0065" />
    </body>
  </worldbody>
</mujoco>
