<mujoco model="train_18_right_bar">
  <compiler angle="radian" autolimits="true" />
  <asset>
    <material name="obj_mat_body" rgba="0.9 0.88 0.84 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_panel" rgba="0.36 0.46 0.58 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_handle" rgba="0.15 0.15 0.16 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_plinth" rgba="0.54 0.528 0.504 1" specular="0.3" shininess="0.3" />
  </asset>
  <worldbody>
    <geom name="obj_carcass_left" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.2325 0.22815 0.43885" size="0.2099 0.009 0.34715" />
    <geom name="obj_carcass_right" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.2325 -0.22815 0.43885" size="0.2099 0.009 0.34715" />
    <geom name="obj_carcass_bottom" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.2325 0 0.1007" size="0.2099 0.21915 0.009" />
    <geom name="obj_carcass_top" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.2325 0 0.777" size="0.2099 0.21915 0.009" />
    <geom name="obj_carcass_back" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.4334 0 0.43885" size="0.009 0.21915 0.32915" />
    <geom name="obj_plinth" type="box" material="obj_mat_plinth" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.2475 0 0.04585" size="0.1749 0.21715 0.04585" />
    <body name="obj_part" pos="0.0196 -0.23715 0.43885">
      <inertial pos="-0.015095 0.256638 0.015055" mass="2.0147" fullinertia="0.119457 0.079573 0.041009 0.001792 0.001385 -0.005096" />
      <joint name="obj_joint" type="hinge" pos="0 0 0" axis="0 0 1" range="0 1.5446" damping="0.0556" frictionloss="0.358" stiffness="0.1815" springref="-0.0914" armature="0.01" />
      <geom name="obj_panel" type="box" material="obj_mat_panel" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.0098 0.23715 0" size="0.0098 0.23715 0.34715" />
      <geom name="handle_bar" type="cylinder" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" fromto="-0.0627 0.42465 -0.0375 -0.0627 0.42465 0.3272" size="0.01" />
      <geom name="handle_post_0" type="cylinder" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" fromto="-0.0196 0.42465 -0.0077 -0.0627 0.42465 -0.0077" size="0.0065" />
      <geom name="handle_post_1" type="cylinder" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" fromto="-0.0196 0.42465 0.2974 -0.0627 0.42465 0.2974" size="0.0065" />
    </body>
  </worldbody>
</mujoco>
