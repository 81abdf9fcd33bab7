<mujoco model="train_15_left_bar">
  <compiler angle="radian" autolimits="true" />
  <asset>
    <material name="obj_mat_body" rgba="0.35 0.36 0.38 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_panel" rgba="0.5 0.3 0.28 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_handle" rgba="0.72 0.72 0.74 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_plinth" rgba="0.21 0.216 0.228 1" specular="0.3" shininess="0.3" />
  </asset>
  <worldbody>
    <geom name="obj_carcass_left" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.2406 0.1891 0.6389" size="0.2194 0.009 0.1843" />
    <geom name="obj_carcass_right" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.2406 -0.1891 0.6389" size="0.2194 0.009 0.1843" />
    <geom name="obj_carcass_bottom" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.2406 0 0.4636" size="0.2194 0.1801 0.009" />
    <geom name="obj_carcass_top" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.2406 0 0.8142" size="0.2194 0.1801 0.009" />
    <geom name="obj_carcass_back" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.451 0 0.6389" size="0.009 0.1801 0.1663" />
    <geom name="obj_wall" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.475 0 0.7" size="0.015 0.5481 0.7" />
    <body name="obj_part" pos="0.0182 0.1981 0.6389">
      <inertial pos="-0.019155 -0.222186 -0.009434" mass="0.9466" fullinertia="0.022783 0.0105 0.013292 -0.001076 -0.000421 -0.001009" />
      <joint name="obj_joint" type="hinge" pos="0 0 0" axis="0 0 -1" range="0 1.5757" damping="0.2593" frictionloss="0.3865" stiffness="0.3431" springref="-0.0855" armature="0.01" />
      <geom name="obj_panel" type="box" material="obj_mat_panel" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.0091 -0.1981 0" size="0.0091 0.1981 0.1843" />
      <geom name="handle_bar" type="cylinder" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" fromto="-0.0725 -0.3352 -0.1643 -0.0725 -0.3352 0.0569" size="0.0084" />
      <geom name="handle_post_0" type="cylinder" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" fromto="-0.0182 -0.3352 -0.1335 -0.0725 -0.3352 -0.1335" size="0.0065" />
      <geom name="handle_post_1" type="cylinder" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" fromto="-0.0182 -0.3352 0.0261 -0.0725 -0.3352 0.0261" size="0.0065" />
    </body>
  </worldbody>
</mujoco>
