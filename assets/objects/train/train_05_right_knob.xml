<mujoco model="train_05_right_knob">
  <compiler angle="radian" autolimits="true" />
  <asset>
    <material name="obj_mat_body" rgba="0.62 0.7 0.66 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_panel" rgba="0.5 0.3 0.28 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_handle" rgba="0.15 0.15 0.16 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_plinth" rgba="0.372 0.42 0.396 1" specular="0.3" shininess="0.3" />
  </asset>
  <worldbody>
    <geom name="obj_wall_left" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.0695 0.48155 0.8518" size="0.05 0.24 0.8518" />
    <geom name="obj_wall_right" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.0695 -0.48155 0.8518" size="0.05 0.24 0.8518" />
    <geom name="obj_wall_lintel" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.0695 0 1.5386" size="0.05 0.24155 0.165" />
    <body name="obj_part" pos="0.0165 -0.27155 0.7078">
      <inertial pos="-0.008637 0.273396 0.001015" mass="5.5044" fullinertia="1.016968 0.881069 0.136338 0.000429 0.000236 -0.001125" />
      <joint name="obj_joint" type="hinge" pos="0 0 0" axis="0 0 1" range="0 1.5465" damping="0.8512" frictionloss="0.9563" stiffness="0.0853" springref="-0.0558" armature="0.01" />
      <geom name="obj_panel" type="box" material="obj_mat_panel" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.00825 0.27155 0" size="0.00825 0.27155 0.6958" />
      <geom name="handle_stem" type="cylinder" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" fromto="-0.0165 0.47475 0.1117 -0.04775 0.47475 0.1117" size="0.006" />
      <geom name="handle_head" type="cylinder" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" fromto="-0.04775 0.47475 0.1117 -0.06265 0.47475 0.1117" size="0.018" />
    </body>
  </worldbody>
</mujoco>
