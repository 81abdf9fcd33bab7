<mujoco model="test_15_left_bar">
  <compiler angle="radian" autolimits="true" />
  <asset>
    <material name="obj_mat_body" rgba="0.8 0.74 0.62 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_panel" rgba="0.58 0.64 0.5 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_handle" rgba="0.72 0.72 0.74 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_plinth" rgba="0.48 0.444 0.372 1" specular="0.3" shininess="0.3" />
  </asset>
  <worldbody>
    <geom name="obj_carcass_left" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.22235 0.16465 0.3718" size="0.20155 0.009 0.2887" />
    <geom name="obj_carcass_right" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.22235 -0.16465 0.3718" size="0.20155 0.009 0.2887" />
    <geom name="obj_carcass_bottom" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.22235 0 0.0921" size="0.20155 0.15565 0.009" />
    <geom name="obj_carcass_top" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.22235 0 0.6515" size="0.20155 0.15565 0.009" />
    <geom name="obj_carcass_back" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.4149 0 0.3718" size="0.009 0.15565 0.2707" />
    <geom name="obj_plinth" type="box" material="obj_mat_plinth" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.23735 0 0.04155" size="0.16655 0.15365 0.04155" />
    <body name="obj_part" pos="0.0178 0.17365 0.3718">
      <inertial pos="-0.013227 -0.184104 0" mass="2.1703" fullinertia="0.079152 0.05708 0.023114 -0.001076 0 0" />
      <joint name="obj_joint" type="hinge" pos="0 0 0" axis="0 0 -1" range="0 1.8784" damping="0.354" frictionloss="0.8782" stiffness="0.0373" springref="-0.0536" armature="0.01" />
      <geom name="obj_panel" type="box" material="obj_mat_panel" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.0089 -0.17365 0" size="0.0089 0.17365 0.2887" />
      <geom name="handle_bar" type="cylinder" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" fromto="-0.0646 -0.29865 -0.13575 -0.0646 -0.29865 0.13575" size="0.00845" />
      <geom name="handle_post_0" type="cylinder" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" fromto="-0.0178 -0.29865 -0.11095 -0.0646 -0.29865 -0.11095" size="0.0065" />
      <geom name="handle_post_1" type="cylinder" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" fromto="-0.0178 -0.29865 0.11095 -0.0646 -0.29865 0.11095" size="0.0065" />
    </body>
  </worldbody>
</mujoco>
