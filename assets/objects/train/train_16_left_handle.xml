<mujoco model="train_16_left_handle">
  <compiler angle="radian" autolimits="true" />
  <asset>
    <material name="obj_mat_body" rgba="0.9 0.88 0.84 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_panel" rgba="0.5 0.3 0.28 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_handle" rgba="0.15 0.15 0.16 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_plinth" rgba="0.54 0.528 0.504 1" specular="0.3" shininess="0.3" />
  </asset>
  <worldbody>
    <geom name="obj_carcass_left" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.2282 0.17635 0.39685" size="0.2078 0.009 0.31195" />
    <geom name="obj_carcass_right" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.2282 -0.17635 0.39685" size="0.2078 0.009 0.31195" />
    <geom name="obj_carcass_bottom" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.2282 0 0.0939" size="0.2078 0.16735 0.009" />
    <geom name="obj_carcass_top" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.2282 0 0.6998" size="0.2078 0.16735 0.009" />
    <geom name="obj_carcass_back" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.427 0 0.39685" size="0.009 0.16735 0.29395" />
    <geom name="obj_plinth" type="box" material="obj_mat_plinth" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.2432 0 0.04245" size="0.1728 0.16535 0.04245" />
    <body name="obj_part" pos="0.0174 0.18535 0.39685">
      <inertial pos="-0.010813 -0.190861 0.000002" mass="1.7261" fullinertia="0.073556 0.053844 0.020149 -0.000414 0 0" />
      <joint name="obj_joint" type="hinge" pos="0 0 0" axis="0 0 -1" range="0 1.8687" damping="0.2372" frictionloss="0.7435" stiffness="0.4451" springref="-0.0558" armature="0.01" />
      <geom name="obj_panel" type="box" material="obj_mat_panel" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.0087 -0.18535 0" size="0.0087 0.18535 0.31195" />
      <geom name="handle_grip" type="box" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.0648 -0.30425 0.00005" size="0.00505 0.00805 0.0718" />
      <geom name="handle_leg_0" type="box" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.0411 -0.30425 -0.06565" size="0.0237 0.00805 0.0061" />
      <geom name="handle_leg_1" type="box" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.0411 -0.30425 0.06575" size="0.0237 0.00805 0.0061" />
    </body>
  </worldbody>
</mujoco>
