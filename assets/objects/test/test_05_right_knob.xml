<mujoco model="test_05_right_knob">
  <compiler angle="radian" autolimits="true" />
  <asset>
    <material name="obj_mat_body" rgba="0.35 0.36 0.38 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_panel" rgba="0.7 0.52 0.34 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_handle" rgba="0.72 0.56 0.25 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_plinth" rgba="0.21 0.216 0.228 1" specular="0.3" shininess="0.3" />
  </asset>
  <worldbody>
    <geom name="obj_carcass_left" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.305 0.28645 0.47145" size="0.2869 0.009 0.40425" />
    <geom name="obj_carcass_right" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.305 -0.28645 0.47145" size="0.2869 0.009 0.40425" />
    <geom name="obj_carcass_bottom" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.305 0 0.0762" size="0.2869 0.27745 0.009" />
    <geom name="obj_carcass_top" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.305 0 0.8667" size="0.2869 0.27745 0.009" />
    <geom name="obj_carcass_back" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.5829 0 0.47145" size="0.009 0.27745 0.38625" />
    <geom name="obj_plinth" type="box" material="obj_mat_plinth" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.32 0 0.0336" size="0.2519 0.27545 0.0336" />
    <body name="obj_part" pos="0.0151 -0.29545 0.47145">
      <inertial pos="-0.009365 0.305096 -0.000002" mass="1.1782" fullinertia="0.096764 0.061576 0.03542 0.000465 0 0.000001" />
      <joint name="obj_joint" type="hinge" pos="0 0 0" axis="0 0 1" range="0 1.9043" damping="0.1723" frictionloss="0.855" stiffness="0.3746" springref="-0.0755" armature="0.01" />
      <geom name="obj_panel" type="box" material="obj_mat_panel" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.00755 0.29545 0" size="0.00755 0.29545 0.40425" />
      <geom name="handle_stem" type="cylinder" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" fromto="-0.0151 0.52275 -0.00005 -0.0489 0.52275 -0.00005" size="0.006" />
      <geom name="handle_head" type="cylinder" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" fromto="-0.0489 0.52275 -0.00005 -0.0635 0.52275 -0.00005" size="0.0161" />
    </body>
  </worldbody>
</mujoco>
