<mujoco model="train_37_up_handle">
  <compiler angle="radian" autolimits="true" />
  <asset>
    <material name="obj_mat_body" rgba="0.35 0.36 0.38 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_panel" rgba="0.5 0.3 0.28 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_handle" rgba="0.15 0.15 0.16 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_plinth" rgba="0.21 0.216 0.228 1" specular="0.3" shininess="0.3" />
  </asset>
  <worldbody>
    <geom name="obj_carcass_left" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.205 0.23735 0.75215" size="0.1841 0.009 0.18265" />
    <geom name="obj_carcass_right" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.205 -0.23735 0.75215" size="0.1841 0.009 0.18265" />
    <geom name="obj_carcass_bottom" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.205 0 0.5785" size="0.1841 0.22835 0.009" />
    <geom name="obj_carcass_top" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.205 0 0.9258" size="0.1841 0.22835 0.009" />
    <geom name="obj_carcass_back" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.3801 0 0.75215" size="0.009 0.22835 0.16465" />
    <geom name="obj_wall" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.4041 0 0.7" size="0.015 0.59635 0.7" />
    <body name="obj_part" pos="0.0179 0 0.9348">
      <inertial pos="-0.013009 0 -0.193435" mass="0.8757" fullinertia="0.026207 0.010042 0.016521 0 -0.000381 0" />
      <joint name="obj_joint" type="hinge" pos="0 0 0" axis="0 1 0" range="0 1.5779" damping="0.1551" frictionloss="0.1931" stiffness="0.2438" springref="-0.0363" armature="0.01" />
      <geom name="obj_panel" type="box" material="obj_mat_panel" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.00895 0 -0.18265" size="0.00895 0.24635 0.18265" />
      <geom name="handle_grip" type="box" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.0611 0 -0.3007" size="0.00595 0.077 0.00955" />
      <geom name="handle_leg_0" type="box" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.0395 -0.0711 -0.3007" size="0.0216 0.0059 0.00955" />
      <geom name="handle_leg_1" type="box" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.0395 0.0711 -0.3007" size="0.0216 0.0059 0.00955" />
    </body>
  </worldbody>
</mujoco>
