<mujoco model="train_00_left_bar">
  <compiler angle="radian" autolimits="true" />
  <asset>
    <material name="obj_mat_body" rgba="0.9 0.88 0.84 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_panel" rgba="0.5 0.3 0.28 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_handle" rgba="0.72 0.72 0.74 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_plinth" rgba="0.54 0.528 0.504 1" specular="0.3" shininess="0.3" />
  </asset>
  <worldbody>
    <geom name="obj_carcass_left" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.24745 0.1763 0.7246" size="0.22535 0.009 0.1953" />
    <geom name="obj_carcass_right" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.24745 -0.1763 0.7246" size="0.22535 0.009 0.1953" />
    <geom name="obj_carcass_bottom" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.24745 0 0.5383" size="0.22535 0.1673 0.009" />
    <geom name="obj_carcass_top" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.24745 0 0.9109" size="0.22535 0.1673 0.009" />
    <geom name="obj_carcass_back" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.4638 0 0.7246" size="0.009 0.1673 0.1773" />
    <geom name="obj_wall" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.4878 0 0.7" size="0.015 0.5353 0.7" />
    <body name="obj_part" pos="0.0191 0.1853 0.7246">
      <inertial pos="-0.018176 -0.206815 -0.009984" mass="0.991" fullinertia="0.023364 0.012157 0.012009 -0.000886 -0.000411 -0.001026" />
      <joint name="obj_joint" type="hinge" pos="0 0 0" axis="0 0 -1" range="0 1.5408" damping="0.1214" frictionloss="0.675" stiffness="0.1402" springref="-0.0722" armature="0.01" />
      <geom name="obj_panel" type="box" material="obj_mat_panel" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.00955 -0.1853 0" size="0.00955 0.1853 0.1953" />
      <geom name="handle_bar" type="cylinder" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" fromto="-0.0636 -0.3105 -0.1753 -0.0636 -0.3105 0.0591" size="0.00875" />
      <geom name="handle_post_0" type="cylinder" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" fromto="-0.0191 -0.3105 -0.1405 -0.0636 -0.3105 -0.1405" size="0.0065" />
      <geom name="handle_post_1" type="cylinder" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" fromto="-0.0191 -0.3105 0.0243 -0.0636 -0.3105 0.0243" size="0.0065" />
    </body>
  </worldbody>
</mujoco>
