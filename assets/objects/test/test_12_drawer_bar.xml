<mujoco model="test_12_drawer_bar">
  <compiler angle="radian" autolimits="true" />
  <asset>
    <material name="obj_mat_body" rgba="0.62 0.7 0.66 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_panel" rgba="0.36 0.46 0.58 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_handle" rgba="0.15 0.15 0.16 1" specular="0.3" shininess="0.3" />
    <material name="obj_mat_plinth" rgba="0.372 0.42 0.396 1" specular="0.3" shininess="0.3" />
  </asset>
  <worldbody>
    <geom name="obj_carcass_left" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.23285 0.3225 0.3451" size="0.20865 0.009 0.2734" />
    <geom name="obj_carcass_right" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.23285 -0.3225 0.3451" size="0.20865 0.009 0.2734" />
    <geom name="obj_carcass_bottom" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.23285 0 0.0807" size="0.20865 0.3135 0.009" />
    <geom name="obj_carcass_top" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.23285 0 0.6095" size="0.20865 0.3135 0.009" />
    <geom name="obj_carcass_back" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.4325 0 0.3451" size="0.009 0.3135 0.2554" />
    <geom name="obj_divider_low" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.22385 0 0.224" size="0.19965 0.3135 0.009" />
    <geom name="obj_divider_high" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.22385 0 0.3687" size="0.19965 0.3135 0.009" />
    <geom name="obj_face_left" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.0106 0.3162 0.3451" size="0.0106 0.0153 0.2734" />
    <geom name="obj_face_right" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.0106 -0.3162 0.3451" size="0.0106 0.0153 0.2734" />
    <geom name="obj_face_low" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.0106 0 0.14485" size="0.0106 0.3009 0.07315" />
    <geom name="obj_face_high" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.0106 0 0.4966" size="0.0106 0.3009 0.1219" />
    <geom name="obj_plinth" type="box" material="obj_mat_plinth" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.24785 0 0.03585" size="0.17365 0.3115 0.03585" />
    <body name="obj_part" pos="0.0212 0 0.29635">
      <inertial pos="0.111949 0 -0.017658" mass="1.5508" fullinertia="0.055793 0.040794 0.091978 0 0.002035 0" />
      <joint name="obj_joint" type="slide" pos="0 0 0" axis="-1 0 0" range="0 0.2054" damping="2.4737" frictionloss="3.6736" stiffness="7.7115" springref="-0.0151" armature="0.05" />
      <geom name="obj_panel" type="box" material="obj_mat_panel" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="-0.0106 0 0" size="0.0106 0.2979 0.07535" />
      <geom name="obj_tray_bottom" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.19115 0 -0.05435" size="0.19115 0.2979 0.005" />
      <geom name="obj_tray_left" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.19115 0.2929 0.005" size="0.19115 0.005 0.05435" />
      <geom name="obj_tray_right" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.19115 -0.2929 0.005" size="0.19115 0.005 0.05435" />
      <geom name="obj_tray_back" type="box" material="obj_mat_body" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" pos="0.3773 0 0.005" size="0.005 0.2879 0.05435" />
      <geom name="handle_bar" type="cylinder" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" fromto="-0.0774 -0.2085 0.00005 -0.0774 0.2085 0.00005" size="0.0112" />
      <geom name="handle_post_0" type="cylinder" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" fromto="-0.0212 -0.1764 0.00005 -0.0774 -0.1764 0.00005" size="0.0065" />
      <geom name="handle_post_1" type="cylinder" material="obj_mat_handle" contype="2" conaffinity="3" friction="0.6 0.005 0.0001" fromto="-0.0212 0.1764 0.00005 -0.0774 0.1764 0.00005" size="0.0065" />
    </body>
  </worldbody>
</mujoco>
