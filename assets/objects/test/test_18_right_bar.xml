<mujoco model="test_18_right_bar">
  <compiler angle="radian" autolimits="true" />
  <asset>
    <material name="obj_mat_body" rgba="0.35 0.36 0.38 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_panel" rgba="0.36 0.46 0.58 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_handle" rgba="0.72 0.56 0.25 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_plinth" rgba="0.21 0.216 0.228 1" specular="0.3" shininess="0.3" />
  </asset>
  <worldbody>
    <geom name="obj_carcass_left" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.1627 0.22615 0.7542" size="0.1362 0.009 0.1574" />
    <geom name="obj_carcass_right" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.1627 -0.22615 0.7542" size="0.1362 0.009 0.1574" />
    <geom name="obj_carcass_bottom" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.1627 0 0.6058" size="0.1362 0.21715 0.009" />
    <geom name="obj_carcass_top" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.1627 0 0.9026" size="0.1362 0.21715 0.009" />
    <geom name="obj_carcass_back" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.2899 0 0.7542" size="0.009 0.21715 0.1394" />
    <geom name="obj_wall" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.3139 0 0.7" size="0.015 0.58515 0.7" />
    <body name="obj_part" pos="0.0235 -0.23515 0.7542">
      <inertial pos="-0.022291 0.25324 -0.013378" mass="0.9079" fullinertia="0.022571 0.007269 0.016281 0.000742 -0.000549 0.000941" />
      <joint name="obj_joint" type="hinge" pos="0 0 0" axis="0 0 1" range="0 1.9161" damping="0.2522" frictionloss="0.6297" stiffness="0.0946" springref="-0.0413" armature="0.01" />
      <geom name="obj_panel" type="box" material="obj_mat_panel" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.01175 0.23515 0" size="0.01175 0.23515 0.1574" />
      <geom name="handle_bar" type="cylinder" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" fromto="-0.0715 0.21115 -0.0707 -0.0715 0.45035 -0.0707" size="0.00915" />
      <geom name="handle_post_0" type="cylinder" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" fromto="-0.0235 0.23435 -0.0707 -0.0715 0.23435 -0.0707" size="0.0065" />
      <geom name="handle_post_1" type="cylinder" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" fromto="-0.0235 0.42715 -0.0707 -0.0715 0.42715 -0.0707" size="0.0065" />
    </body>
  </worldbody>
</mujoco>
