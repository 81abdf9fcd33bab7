<mujoco model="train_31_left_handle">
  <compiler angle="radian" autolimits="true" />
  <asset>
    <material name="obj_mat_body" rgba="0.76 0.6 0.42 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_panel" rgba="0.7 0.52 0.34 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_handle" rgba="0.72 0.72 0.74 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_plinth" rgba="0.456 0.36 0.252 1" specular="0.3" shininess="0.3" />
  </asset>
  <worldbody>
    <geom name="obj_wall_left" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.0732 0.50965 0.85775" size="0.05 0.24 0.85775" />
    <geom name="obj_wall_right" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.0732 -0.50965 0.85775" size="0.05 0.24 0.85775" />
    <geom name="obj_wall_lintel" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.0732 0 1.5505" size="0.05 0.26965 0.165" />
    <body name="obj_part" pos="0.0202 0.29965 0.71375">
      <inertial pos="-0.011062 -0.305237 0.002064" mass="3.5954" fullinertia="0.688031 0.578161 0.11043 -0.000849 0.000314 0.001822" />
      <joint name="obj_joint" type="hinge" pos="0 0 0" axis="0 0 -1" range="0 1.5065" damping="0.2417" frictionloss="0.8448" stiffness="0.4663" springref="-0.092" armature="0.01" />
      <geom name="obj_panel" type="box" material="obj_mat_panel" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.0101 -0.29965 0" size="0.0101 0.29965 0.70175" />
      <geom name="handle_grip" type="box" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.0624 -0.55075 0.09275" size="0.00505 0.00955 0.0588" />
      <geom name="handle_leg_0" type="box" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.0413 -0.55075 0.03925" size="0.0211 0.00955 0.0053" />
      <geom name="handle_leg_1" type="box" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.0413 -0.55075 0.14625" size="0.0211 0.00955 0.0053" />
    </body>
  </worldbody>
</mujoco>
