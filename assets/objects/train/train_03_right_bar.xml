<mujoco model="train_03_right_bar">
  <compiler angle="radian" autolimits="true" />
  <asset>
    <material name="obj_mat_body" rgba="0.9 0.88 0.84 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_panel" rgba="0.86 0.8 0.7 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_handle" rgba="0.72 0.72 0.74 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_plinth" rgba="0.54 0.528 0.504 1" specular="0.3" shininess="0.3" />
  </asset>
  <worldbody>
    <geom name="obj_carcass_left" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.22985 0.19045 0.4292" size="0.20975 0.009 0.3241" />
    <geom name="obj_carcass_right" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.22985 -0.19045 0.4292" size="0.20975 0.009 0.3241" />
    <geom name="obj_carcass_bottom" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.22985 0 0.1141" size="0.20975 0.18145 0.009" />
    <geom name="obj_carcass_top" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.22985 0 0.7443" size="0.20975 0.18145 0.009" />
    <geom name="obj_carcass_back" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.4306 0 0.4292" size="0.009 0.18145 0.3061" />
    <geom name="obj_plinth" type="box" material="obj_mat_plinth" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.24485 0 0.05255" size="0.17475 0.17945 0.05255" />
    <body name="obj_part" pos="0.0171 -0.19945 0.4292">
      <inertial pos="-0.013411 0.212537 0" mass="2.0846" fullinertia="0.096383 0.068675 0.028745 0.001221 0 0" />
      <joint name="obj_joint" type="hinge" pos="0 0 0" axis="0 0 1" range="0 1.5702" damping="0.0902" frictionloss="0.6214" stiffness="0.1948" springref="-0.0622" armature="0.01" />
      <geom name="obj_panel" type="box" material="obj_mat_panel" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.00855 0.19945 0" size="0.00855 0.19945 0.3241" />
      <geom name="handle_bar" type="cylinder" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" fromto="-0.0609 0.33305 -0.1736 -0.0609 0.33305 0.1736" size="0.00865" />
      <geom name="handle_post_0" type="cylinder" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" fromto="-0.0171 0.33305 -0.143 -0.0609 0.33305 -0.143" size="0.0065" />
      <geom name="handle_post_1" type="cylinder" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" fromto="-0.0171 0.33305 0.143 -0.0609 0.33305 0.143" size="0.0065" />
    </body>
  </worldbody>
</mujoco>
