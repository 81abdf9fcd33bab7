<mujoco model="train_44_drawer_knob">
  <compiler angle="radian" autolimits="true" />
  <asset>
    <material name="obj_mat_body" rgba="0.76 0.6 0.42 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_panel" rgba="0.95 0.95 0.93 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_handle" rgba="0.72 0.56 0.25 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_plinth" rgba="0.456 0.36 0.252 1" specular="0.3" shininess="0.3" />
  </asset>
  <worldbody>
    <geom name="obj_carcass_left" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.26345 0.3171 0.4355" size="0.24435 0.009 0.3465" />
    <geom name="obj_carcass_right" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.26345 -0.3171 0.4355" size="0.24435 0.009 0.3465" />
    <geom name="obj_carcass_bottom" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.26345 0 0.098" size="0.24435 0.3081 0.009" />
    <geom name="obj_carcass_top" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.26345 0 0.773" size="0.24435 0.3081 0.009" />
    <geom name="obj_carcass_back" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.4988 0 0.4355" size="0.009 0.3081 0.3285" />
    <geom name="obj_divider_low" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.25445 0 0.2705" size="0.23535 0.3081 0.009" />
    <geom name="obj_divider_high" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.25445 0 0.3883" size="0.23535 0.3081 0.009" />
    <geom name="obj_face_left" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.00805 0.3057 0.4355" size="0.00805 0.0204 0.3465" />
    <geom name="obj_face_right" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.00805 -0.3057 0.4355" size="0.00805 0.0204 0.3465" />
    <geom name="obj_face_low" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.00805 0 0.17675" size="0.00805 0.2853 0.08775" />
    <geom name="obj_face_high" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.00805 0 0.58815" size="0.00805 0.2853 0.19385" />
    <geom name="obj_plinth" type="box" material="obj_mat_plinth" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.27845 0 0.0445" size="0.20935 0.3061 0.0445" />
    <body name="obj_part" pos="0.0161 0 0.3294">
      <inertial pos="0.185101 0 -0.019628" mass="1.5759" fullinertia="0.05339 0.046631 0.097197 0 0.001138 0" />
      <joint name="obj_joint" type="slide" pos="0 0 0" axis="-1 0 0" range="0 0.2006" damping="4.5934" frictionloss="3.3973" stiffness="1.9982" springref="-0.0153" armature="0.05" />
      <geom name="obj_panel" type="box" material="obj_mat_panel" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.00805 0 0" size="0.00805 0.2823 0.0619" />
      <geom name="obj_tray_bottom" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.22685 0 -0.0409" size="0.22685 0.2823 0.005" />
      <geom name="obj_tray_left" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.22685 0.2773 0.005" size="0.22685 0.005 0.0409" />
      <geom name="obj_tray_right" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.22685 -0.2773 0.005" size="0.22685 0.005 0.0409" />
      <geom name="obj_tray_back" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.4487 0 0.005" size="0.005 0.2723 0.0409" />
      <geom name="handle_stem" type="cylinder" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" fromto="-0.0161 0 0.0001 -0.0501 0 0.0001" size="0.006" />
      <geom name="handle_head" type="cylinder" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" fromto="-0.0501 0 0.0001 -0.0647 0 0.0001" size="0.01895" />
    </body>
  </worldbody>
</mujoco>
