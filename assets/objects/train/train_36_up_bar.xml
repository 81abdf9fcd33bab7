<mujoco model="train_36_up_bar">
  <compiler angle="radian" autolimits="true" />
  <asset>
    <material name="obj_mat_body" rgba="0.76 0.6 0.42 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_panel" rgba="0.36 0.46 0.58 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_handle" rgba="0.15 0.15 0.16 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_plinth" rgba="0.456 0.36 0.252 1" specular="0.3" shininess="0.3" />
  </asset>
  <worldbody>
    <geom name="obj_carcass_left" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.1739 0.31115 0.70715" size="0.1531 0.009 0.17475" />
    <geom name="obj_carcass_right" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.1739 -0.31115 0.70715" size="0.1531 0.009 0.17475" />
    <geom name="obj_carcass_bottom" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.1739 0 0.5414" size="0.1531 0.30215 0.009" />
    <geom name="obj_carcass_top" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.1739 0 0.8729" size="0.1531 0.30215 0.009" />
    <geom name="obj_carcass_back" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.318 0 0.70715" size="0.009 0.30215 0.15675" />
    <geom name="obj_wall" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.342 0 0.7" size="0.015 0.67015 0.7" />
    <body name="obj_part" pos="0.0178 0 0.8819">
      <inertial pos="-0.017772 0 -0.193528" mass="1.0859" fullinertia="0.043453 0.011845 0.032612 0 -0.000961 0" />
      <joint name="obj_joint" type="hinge" pos="0 0 0" axis="0 1 0" range="0 1.3857" damping="0.1307" frictionloss="0.2784" stiffness="0.0114" springref="-0.0015" armature="0.01" />
      <geom name="obj_panel" type="box" material="obj_mat_panel" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.0089 0 -0.17475" size="0.0089 0.32015 0.17475" />
      <geom name="handle_bar" type="cylinder" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" fromto="-0.0685 -0.12005 -0.2933 -0.0685 0.12005 -0.2933" size="0.0104" />
      <geom name="handle_post_0" type="cylinder" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" fromto="-0.0178 -0.08515 -0.2933 -0.0685 -0.08515 -0.2933" size="0.0065" />
      <geom name="handle_post_1" type="cylinder" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" fromto="-0.0178 0.08515 -0.2933 -0.0685 0.08515 -0.2933" size="0.0065" />
    </body>
  </worldbody>
</mujoco>
