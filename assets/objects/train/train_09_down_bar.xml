<mujoco model="train_09_down_bar">
  <compiler angle="radian" autolimits="true" />
  <asset>
    <material name="obj_mat_body" rgba="0.8 0.74 0.62 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_panel" rgba="0.7 0.52 0.34 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_handle" rgba="0.72 0.72 0.74 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_plinth" rgba="0.48 0.444 0.372 1" specular="0.3" shininess="0.3" />
  </asset>
  <worldbody>
    <geom name="obj_carcass_left" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.1904 0.24005 0.6088" size="0.1711 0.009 0.1435" />
    <geom name="obj_carcass_right" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.1904 -0.24005 0.6088" size="0.1711 0.009 0.1435" />
    <geom name="obj_carcass_bottom" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.1904 0 0.4743" size="0.1711 0.23105 0.009" />
    <geom name="obj_carcass_top" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.1904 0 0.7433" size="0.1711 0.23105 0.009" />
    <geom name="obj_carcass_back" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.3525 0 0.6088" size="0.009 0.23105 0.1255" />
    <geom name="obj_wall" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.3765 0 0.7" size="0.015 0.59905 0.7" />
    <body name="obj_part" pos="0.0163 0 0.4653">
      <inertial pos="-0.019368 0 0.166953" mass="0.8226" fullinertia="0.020533 0.006238 0.015055 0 0.000722 0" />
      <joint name="obj_joint" type="hinge" pos="0 0 0" axis="0 -1 0" range="0 1.3687" damping="0.2404" frictionloss="0.321" stiffness="1.6089" springref="-0.1062" armature="0.01" />
      <geom name="obj_panel" type="box" material="obj_mat_panel" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.00815 0 0.1435" size="0.00815 0.24905 0.1435" />
      <geom name="handle_bar" type="cylinder" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" fromto="-0.0603 -0.1494 0.2452 -0.0603 0.1494 0.2452" size="0.0081" />
      <geom name="handle_post_0" type="cylinder" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" fromto="-0.0163 -0.1154 0.2452 -0.0603 -0.1154 0.2452" size="0.0065" />
      <geom name="handle_post_1" type="cylinder" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" fromto="-0.0163 0.1154 0.2452 -0.0603 0.1154 0.2452" size="0.0065" />
    </body>
  </worldbody>
</mujoco>
