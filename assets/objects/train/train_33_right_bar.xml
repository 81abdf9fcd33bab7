<mujoco model="train_33_right_bar">
  <compiler angle="radian" autolimits="true" />
  <asset>
    <material name="obj_mat_body" rgba="0.9 0.88 0.84 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_panel" rgba="0.95 0.95 0.93 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_handle" rgba="0.72 0.72 0.74 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_plinth" rgba="0.54 0.528 0.504 1" specular="0.3" shininess="0.3" />
  </asset>
  <worldbody>
    <geom name="obj_wall_left" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.074 0.52905 0.84985" size="0.05 0.24 0.84985" />
    <geom name="obj_wall_right" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.074 -0.52905 0.84985" size="0.05 0.24 0.84985" />
    <geom name="obj_wall_lintel" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.074 0 1.5347" size="0.05 0.28905 0.165" />
    <body name="obj_part" pos="0.021 -0.31905 0.70585">
      <inertial pos="-0.012529 0.329239 0.00649" mass="4.6659" fullinertia="0.889858 0.726394 0.164783 0.002382 0.001517 -0.007619" />
      <joint name="obj_joint" type="hinge" pos="0 0 0" axis="0 0 1" range="0 1.5329" damping="0.5439" frictionloss="0.5197" stiffness="0.0906" springref="-0.0641" armature="0.01" />
      <geom name="obj_panel" type="box" material="obj_mat_panel" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.0105 0.31905 0" size="0.0105 0.31905 0.69385" />
      <geom name="handle_bar" type="cylinder" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" fromto="-0.0658 0.58085 0.0308 -0.0658 0.58085 0.3027" size="0.0092" />
      <geom name="handle_post_0" type="cylinder" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" fromto="-0.021 0.58085 0.0589 -0.0658 0.58085 0.0589" size="0.0065" />
      <geom name="handle_post_1" type="cylinder" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" fromto="-0.021 0.58085 0.2746 -0.0658 0.58085 0.2746" size="0.0065" />
    </body>
  </worldbody>
</mujoco>
