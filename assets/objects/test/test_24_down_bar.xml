<mujoco model="test_24_down_bar">
  <compiler angle="radian" autolimits="true" />
  <asset>
    <material name="obj_mat_body" rgba="0.76 0.6 0.42 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_panel" rgba="0.58 0.64 0.5 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_handle" rgba="0.72 0.56 0.25 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_plinth" rgba="0.456 0.36 0.252 1" specular="0.3" shininess="0.3" />
  </asset>
  <worldbody>
    <geom name="obj_carcass_left" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.2548 0.17115 0.39115" size="0.2287 0.009 0.22205" />
    <geom name="obj_carcass_right" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.2548 -0.17115 0.39115" size="0.2287 0.009 0.22205" />
    <geom name="obj_carcass_bottom" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.2548 0 0.1781" size="0.2287 0.16215 0.009" />
    <geom name="obj_carcass_top" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.2548 0 0.6042" size="0.2287 0.16215 0.009" />
    <geom name="obj_carcass_back" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.4745 0 0.39115" size="0.009 0.16215 0.20405" />
    <geom name="obj_plinth" type="box" material="obj_mat_plinth" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.2698 0 0.08455" size="0.1937 0.16015 0.08455" />
    <body name="obj_part" pos="0.0231 0 0.1691">
      <inertial pos="-0.018491 0 0.245698" mass="1.2088" fullinertia="0.033437 0.021874 0.012429 0 0.001256 0" />
      <joint name="obj_joint" type="hinge" pos="0 0 0" axis="0 -1 0" range="0 1.1026" damping="0.1952" frictionloss="0.1622" stiffness="3.7801" springref="-0.1108" armature="0.01" />
      <geom name="obj_panel" type="box" material="obj_mat_panel" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.01155 0 0.22205" size="0.01155 0.18015 0.22205" />
      <geom name="handle_bar" type="cylinder" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" fromto="-0.0655 -0.1081 0.3954 -0.0655 0.1081 0.3954" size="0.0099" />
      <geom name="handle_post_0" type="cylinder" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" fromto="-0.0231 -0.0802 0.3954 -0.0655 -0.0802 0.3954" size="0.0065" />
      <geom name="handle_post_1" type="cylinder" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" fromto="-0.0231 0.0802 0.3954 -0.0655 0.0802 0.3954" size="0.0065" />
    </body>
  </worldbody>
</mujoco>
