<mujoco model="test_19_right_handle">
  <compiler angle="radian" autolimits="true" />
  <asset>
    <material name="obj_mat_body" rgba="0.55 0.38 0.24 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_panel" rgba="0.95 0.95 0.93 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_handle" rgba="0.72 0.72 0.74 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_plinth" rgba="0.33 0.228 0.144 1" specular="0.3" shininess="0.3" />
  </asset>
  <worldbody>
    <geom name="obj_carcass_left" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.26415 0.1675 0.38345" size="0.24005 0.009 0.31655" />
    <geom name="obj_carcass_right" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.26415 -0.1675 0.38345" size="0.24005 0.009 0.31655" />
    <geom name="obj_carcass_bottom" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.26415 0 0.0759" size="0.24005 0.1585 0.009" />
    <geom name="obj_carcass_top" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.26415 0 0.691" size="0.24005 0.1585 0.009" />
    <geom name="obj_carcass_back" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.4952 0 0.38345" size="0.009 0.1585 0.29855" />
    <geom name="obj_plinth" type="box" material="obj_mat_plinth" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.27915 0 0.03345" size="0.20505 0.1565 0.03345" />
    <body name="obj_part" pos="0.0211 -0.1765 0.38345">
      <inertial pos="-0.012442 0.181671 0.000002" mass="1.6864" fullinertia="0.071561 0.054163 0.017781 0.000331 0 0" />
      <joint name="obj_joint" type="hinge" pos="0 0 0" axis="0 0 1" range="0 1.6092" damping="0.2621" frictionloss="0.4219" stiffness="0.2577" springref="-0.0412" armature="0.01" />
      <geom name="obj_panel" type="box" material="obj_mat_panel" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.01055 0.1765 0" size="0.01055 0.1765 0.31655" />
      <geom name="handle_grip" type="box" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.0579 0.2855 0.00005" size="0.00405 0.0112 0.085" />
      <geom name="handle_leg_0" type="box" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.0395 0.2855 -0.07855" size="0.0184 0.0112 0.0064" />
      <geom name="handle_leg_1" type="box" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.0395 0.2855 0.07865" size="0.0184 0.0112 0.0064" />
    </body>
  </worldbody>
</mujoco>
