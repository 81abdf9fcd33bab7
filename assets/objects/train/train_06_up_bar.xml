<mujoco model="train_06_up_bar">
  <compiler angle="radian" autolimits="true" />
  <asset>
    <material name="obj_mat_body" rgba="0.55 0.38 0.24 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_panel" rgba="0.58 0.64 0.5 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_handle" rgba="0.72 0.56 0.25 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_plinth" rgba="0.33 0.228 0.144 1" specular="0.3" shininess="0.3" />
  </asset>
  <worldbody>
    <geom name="obj_carcass_left" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.1888 0.28115 0.75685" size="0.1678 0.009 0.16085" />
    <geom name="obj_carcass_right" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.1888 -0.28115 0.75685" size="0.1678 0.009 0.16085" />
    <geom name="obj_carcass_bottom" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.1888 0 0.605" size="0.1678 0.27215 0.009" />
    <geom name="obj_carcass_top" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.1888 0 0.9087" size="0.1678 0.27215 0.009" />
    <geom name="obj_carcass_back" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.3476 0 0.75685" size="0.009 0.27215 0.14285" />
    <geom name="obj_wall" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.3716 0 0.7" size="0.015 0.64015 0.7" />
    <body name="obj_part" pos="0.018 0 0.9177">
      <inertial pos="-0.021724 0 -0.182444" mass="0.8262" fullinertia="0.026276 0.007316 0.019956 0 -0.000771 0" />
      <joint name="obj_joint" type="hinge" pos="0 0 0" axis="0 1 0" range="0 1.3675" damping="0.055" frictionloss="0.2462" stiffness="0.2027" springref="-0.0444" armature="0.01" />
      <geom name="obj_panel" type="box" material="obj_mat_panel" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.009 0 -0.16085" size="0.009 0.29015 0.16085" />
      <geom name="handle_bar" type="cylinder" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" fromto="-0.0688 -0.1465 -0.2558 -0.0688 0.1465 -0.2558" size="0.00905" />
      <geom name="handle_post_0" type="cylinder" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" fromto="-0.018 -0.1192 -0.2558 -0.0688 -0.1192 -0.2558" size="0.0065" />
      <geom name="handle_post_1" type="cylinder" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" fromto="-0.018 0.1192 -0.2558 -0.0688 0.1192 -0.2558" size="0.0065" />
    </body>
  </worldbody>
</mujoco>
