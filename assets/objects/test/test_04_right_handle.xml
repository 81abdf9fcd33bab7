<mujoco model="test_04_right_handle">
  <compiler angle="radian" autolimits="true" />
  <asset>
    <material name="obj_mat_body" rgba="0.62 0.7 0.66 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_panel" rgba="0.58 0.64 0.5 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_handle" rgba="0.15 0.15 0.16 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_plinth" rgba="0.372 0.42 0.396 1" specular="0.3" shininess="0.3" />
  </asset>
  <worldbody>
    <geom name="obj_carcass_left" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.2132 0.15665 0.3846" size="0.1937 0.009 0.3206" />
    <geom name="obj_carcass_right" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.2132 -0.15665 0.3846" size="0.1937 0.009 0.3206" />
    <geom name="obj_carcass_bottom" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.2132 0 0.073" size="0.1937 0.14765 0.009" />
    <geom name="obj_carcass_top" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.2132 0 0.6962" size="0.1937 0.14765 0.009" />
    <geom name="obj_carcass_back" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.3979 0 0.3846" size="0.009 0.14765 0.3026" />
    <geom name="obj_plinth" type="box" material="obj_mat_plinth" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.2282 0 0.032" size="0.1587 0.14565 0.032" />
    <body name="obj_part" pos="0.0165 -0.16565 0.3846">
      <inertial pos="-0.010214 0.170607 0.010406" mass="1.5799" fullinertia="0.069119 0.054828 0.014609 0.000288 0.000605 -0.001528" />
      <joint name="obj_joint" type="hinge" pos="0 0 0" axis="0 0 1" range="0 1.5878" damping="0.1805" frictionloss="0.3445" stiffness="0.4846" springref="-0.0536" armature="0.01" />
      <geom name="obj_panel" type="box" material="obj_mat_panel" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.00825 0.16565 0" size="0.00825 0.16565 0.3206" />
      <geom name="handle_grip" type="box" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.0535 0.26355 0.2055" size="0.00815 0.0105 0.04315" />
      <geom name="handle_leg_0" type="box" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.035 0.26355 0.16745" size="0.0185 0.0105 0.0051" />
      <geom name="handle_leg_1" type="box" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.035 0.26355 0.24355" size="0.0185 0.0105 0.0051" />
    </body>
  </worldbody>
</mujoco>
