<mujoco model="test_21_up_bar">
  <compiler angle="radian" autolimits="true" />
  <asset>
    <material name="obj_mat_body" rgba="0.9 0.88 0.84 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_panel" rgba="0.7 0.52 0.34 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_handle" rgba="0.15 0.15 0.16 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_plinth" rgba="0.54 0.528 0.504 1" specular="0.3" shininess="0.3" />
  </asset>
  <worldbody>
    <geom name="obj_carcass_left" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.22615 0.27125 0.70335" size="0.20425 0.009 0.15575" />
    <geom name="obj_carcass_right" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.22615 -0.27125 0.70335" size="0.20425 0.009 0.15575" />
    <geom name="obj_carcass_bottom" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.22615 0 0.5566" size="0.20425 0.26225 0.009" />
    <geom name="obj_carcass_top" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.22615 0 0.8501" size="0.20425 0.26225 0.009" />
    <geom name="obj_carcass_back" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.4214 0 0.70335" size="0.009 0.26225 0.13775" />
    <geom name="obj_wall" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.4454 0 0.7" size="0.015 0.63025 0.7" />
    <body name="obj_part" pos="0.0189 0 0.8591">
      <inertial pos="-0.020834 0 -0.18314" mass="0.8336" fullinertia="0.025709 0.007469 0.018988 0 -0.000819 0" />
      <joint name="obj_joint" type="hinge" pos="0 0 0" axis="0 1 0" range="0 1.2659" damping="0.2331" frictionloss="0.1538" stiffness="0.2339" springref="-0.0037" armature="0.01" />
      <geom name="obj_panel" type="box" material="obj_mat_panel" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.00945 0 -0.15575" size="0.00945 0.28025 0.15575" />
      <geom name="handle_bar" type="cylinder" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" fromto="-0.0579 -0.16815 -0.2694 -0.0579 0.16815 -0.2694" size="0.01215" />
      <geom name="handle_post_0" type="cylinder" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" fromto="-0.0189 -0.14795 -0.2694 -0.0579 -0.14795 -0.2694" size="0.0065" />
      <geom name="handle_post_1" type="cylinder" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" fromto="-0.0189 0.14795 -0.2694 -0.0579 0.14795 -0.2694" size="0.0065" />
    </body>
  </worldbody>
</mujoco>
