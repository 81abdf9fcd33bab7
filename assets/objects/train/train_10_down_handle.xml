<mujoco model="train_10_down_handle">
  <compiler angle="radian" autolimits="true" />
  <asset>
    <material name="obj_mat_body" rgba="0.55 0.38 0.24 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_panel" rgba="0.5 0.3 0.28 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_handle" rgba="0.15 0.15 0.16 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_plinth" rgba="0.33 0.228 0.144 1" specular="0.3" shininess="0.3" />
  </asset>
  <worldbody>
    <geom name="obj_carcass_left" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.2432 0.27135 0.68875" size="0.2236 0.009 0.20425" />
    <geom name="obj_carcass_right" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.2432 -0.27135 0.68875" size="0.2236 0.009 0.20425" />
    <geom name="obj_carcass_bottom" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.2432 0 0.4935" size="0.2236 0.26235 0.009" />
    <geom name="obj_carcass_top" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.2432 0 0.884" size="0.2236 0.26235 0.009" />
    <geom name="obj_carcass_back" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.4578 0 0.68875" size="0.009 0.26235 0.18625" />
    <geom name="obj_wall" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.4818 0 0.7" size="0.015 0.63035 0.7" />
    <body name="obj_part" pos="0.0166 0 0.4845">
      <inertial pos="-0.010979 0 0.214448" mass="1.2783" fullinertia="0.050235 0.018835 0.031758 0 0.000523 0" />
      <joint name="obj_joint" type="hinge" pos="0 0 0" axis="0 -1 0" range="0 1.3228" damping="0.0674" frictionloss="0.1901" stiffness="3.6187" springref="-0.0969" armature="0.01" />
      <geom name="obj_panel" type="box" material="obj_mat_panel" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.0083 0 0.20425" size="0.0083 0.28035 0.20425" />
      <geom name="handle_grip" type="box" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.0592 0 0.3672" size="0.00695 0.06695 0.00725" />
      <geom name="handle_leg_0" type="box" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.0379 -0.06025 0.3672" size="0.0213 0.0067 0.00725" />
      <geom name="handle_leg_1" type="box" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.0379 0.06025 0.3672" size="0.0213 0.0067 0.00725" />
    </body>
  </worldbody>
</mujoco>
