<mujoco model="train_07_up_handle">
  <compiler angle="radian" autolimits="true" />
  <asset>
    <material name="obj_mat_body" rgba="0.8 0.74 0.62 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_panel" rgba="0.36 0.46 0.58 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_handle" rgba="0.72 0.56 0.25 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_plinth" rgba="0.48 0.444 0.372 1" specular="0.3" shininess="0.3" />
  </asset>
  <worldbody>
    <geom name="obj_carcass_left" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.18415 0.3134 0.7557" size="0.16475 0.009 0.185" />
    <geom name="obj_carcass_right" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.18415 -0.3134 0.7557" size="0.16475 0.009 0.185" />
    <geom name="obj_carcass_bottom" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.18415 0 0.5797" size="0.16475 0.3044 0.009" />
    <geom name="obj_carcass_top" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.18415 0 0.9317" size="0.16475 0.3044 0.009" />
    <geom name="obj_carcass_back" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.3399 0 0.7557" size="0.009 0.3044 0.167" />
    <geom name="obj_wall" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.3639 0 0.7" size="0.015 0.6724 0.7" />
    <body name="obj_part" pos="0.0164 0 0.9407">
      <inertial pos="-0.01144 0 -0.195485" mass="0.9957" fullinertia="0.043598 0.011854 0.03205 0 -0.000387 0" />
      <joint name="obj_joint" type="hinge" pos="0 0 0" axis="0 1 0" range="0 1.6477" damping="0.2014" frictionloss="0.1662" stiffness="0.1805" springref="-0.0418" armature="0.01" />
      <geom name="obj_panel" type="box" material="obj_mat_panel" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.0082 0 -0.185" size="0.0082 0.3224 0.185" />
      <geom name="handle_grip" type="box" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.0568 0 -0.3155" size="0.00605 0.06355 0.0076" />
      <geom name="handle_leg_0" type="box" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.0366 -0.05695 -0.3155" size="0.0202 0.0066 0.0076" />
      <geom name="handle_leg_1" type="box" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.0366 0.05695 -0.3155" size="0.0202 0.0066 0.0076" />
    </body>
  </worldbody>
</mujoco>
