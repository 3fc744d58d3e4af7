<mujoco model="caterpillar_vertical">
  <compiler angle="radian" inertiafromgeom="false"/>

  <option timestep="0.00125" integrator="implicitfast"/>

  <statistic meansize="0.001" extent="0.05"/>

  <visual>
    <global offwidth="1280" offheight="960"/>
    <quality shadowsize="0"/>
    <map znear="0.001"/>
  </visual>

  <default>
    <joint solreflimit="0.0025" solimplimit="0.95 0.99 1e-05"/>
    <geom contype="0" conaffinity="0" solref="0.0025" solimp="0.95 0.99 1e-05"/>
    <site size="0.0001 0.0001 0.0001" group="3"/>

    <equality solref="0.0025" solimp="0.95 0.99 1e-05"/>

    <tendon width="0.00012"/>
    <default class="visual">
      <geom group="1"/>
    </default>
    <default class="foot">
      <geom contype="1" gap="0.0001" rgba="0.1 0.6 0.1 1"/>
    </default>
  </default>

  <worldbody>
    <geom name="terrain_0" size="0.025 0.01 0.001" pos="0.025 0 -0.001" type="box" conaffinity="1" rgba="0.72 0.72 0.68 1"/>
    <geom name="terrain_1" size="0.000304515 0.01 0.001" pos="0.0502945 0 -0.000995968" quat="0.999975 0 -0.00701243 0" type="box" conaffinity="1" rgba="0.72 0.72 0.68 1"/>
    <geom name="terrain_2" size="0.000304515 0.01 0.001" pos="0.0508832 0 -0.000979449" quat="0.999779 0 -0.0210359 0" type="box" conaffinity="1" rgba="0.72 0.72 0.68 1"/>
    <geom name="terrain_3" size="0.000304515 0.01 0.001" pos="0.0514713 0 -0.000946425" quat="0.999385 0 -0.0350552 0" type="box" conaffinity="1" rgba="0.72 0.72 0.68 1"/>
    <geom name="terrain_4" size="0.000304515 0.01 0.001" pos="0.0520582 0 -0.000896922" quat="0.998795 0 -0.0490677 0" type="box" conaffinity="1" rgba="0.72 0.72 0.68 1"/>
    <geom name="terrain_5" size="0.000304515 0.01 0.001" pos="0.0526434 0 -0.000830978" quat="0.998009 0 -0.0630705 0" type="box" conaffinity="1" rgba="0.72 0.72 0.68 1"/>
    <geom name="terrain_6" size="0.000304515 0.01 0.001" pos="0.0532266 0 -0.000748645" quat="0.997026 0 -0.0770608 0" type="box" conaffinity="1" rgba="0.72 0.72 0.68 1"/>
    <geom name="terrain_7" size="0.000304515 0.01 0.001" pos="0.0538073 0 -0.000649988" quat="0.995848 0 -0.0910361 0" type="box" conaffinity="1" rgba="0.72 0.72 0.68 1"/>
    <geom name="terrain_8" size="0.000304515 0.01 0.001" pos="0.0543849 0 -0.000535085" quat="0.994473 0 -0.104993 0" type="box" conaffinity="1" rgba="0.72 0.72 0.68 1"/>
    <geom name="terrain_9" size="0.000304515 0.01 0.001" pos="0.0549591 0 -0.000404026" quat="0.992903 0 -0.11893 0" type="box" conaffinity="1" rgba="0.72 0.72 0.68 1"/>
    <geom name="terrain_10" size="0.000304515 0.01 0.001" pos="0.0555295 0 -0.000256914" quat="0.991137 0 -0.132843 0" type="box" conaffinity="1" rgba="0.72 0.72 0.68 1"/>
    <geom name="terrain_11" size="0.000304515 0.01 0.001" pos="0.0560954 0 -9.38648e-05" quat="0.989177 0 -0.14673 0" type="box" conaffinity="1" rgba="0.72 0.72 0.68 1"/>
    <geom name="terrain_12" size="0.000304515 0.01 0.001" pos="0.0566566 0 8.4993e-05" quat="0.987021 0 -0.160589 0" type="box" conaffinity="1" rgba="0.72 0.72 0.68 1"/>
    <geom name="terrain_13" size="0.000304515 0.01 0.001" pos="0.0572125 0 0.000279519" quat="0.984672 0 -0.174415 0" type="box" conaffinity="1" rgba="0.72 0.72 0.68 1"/>
    <geom name="terrain_14" size="0.000304515 0.01 0.001" pos="0.0577627 0 0.00048956" quat="0.982129 0 -0.188208 0" type="box" conaffinity="1" rgba="0.72 0.72 0.68 1"/>
    <geom name="terrain_15" size="0.000304515 0.01 0.001" pos="0.0583069 0 0.00071495" quat="0.979393 0 -0.201963 0" type="box" conaffinity="1" rgba="0.72 0.72 0.68 1"/>
    <geom name="terrain_16" size="0.000304515 0.01 0.001" pos="0.0588445 0 0.000955513" quat="0.976464 0 -0.215679 0" type="box" conaffinity="1" rgba="0.72 0.72 0.68 1"/>
    <geom name="terrain_17" size="0.000304515 0.01 0.001" pos="0.0593751 0 0.00121106" quat="0.973344 0 -0.229352 0" type="box" conaffinity="1" rgba="0.72 0.72 0.68 1"/>
    <geom name="terrain_18" size="0.000304515 0.01 0.001" pos="0.0598984 0 0.00148139" quat="0.970031 0 -0.24298 0" type="box" conaffinity="1" rgba="0.72 0.72 0.68 1"/>
    <geom name="terrain_19" size="0.000304515 0.01 0.001" pos="0.0604139 0 0.00176629" quat="0.966528 0 -0.25656 0" type="box" conaffinity="1" rgba="0.72 0.72 0.68 1"/>
    <geom name="terrain_20" size="0.000304515 0.01 0.001" pos="0.0609212 0 0.00206553" quat="0.962835 0 -0.27009 0" type="box" conaffinity="1" rgba="0.72 0.72 0.68 1"/>
    <geom name="terrain_21" size="0.000304515 0.01 0.001" pos="0.0614199 0 0.00237888" quat="0.958952 0 -0.283567 0" type="box" conaffinity="1" rgba="0.72 0.72 0.68 1"/>
    <geom name="terrain_22" size="0.000304515 0.01 0.001" pos="0.0619096 0 0.0027061" quat="0.954881 0 -0.296988 0" type="box" conaffinity="1" rgba="0.72 0.72 0.68 1"/>
    <geom name="terrain_23" size="0.000304515 0.01 0.001" pos="0.0623899 0 0.00304692" quat="0.950622 0 -0.310351 0" type="box" conaffinity="1" rgba="0.72 0.72 0.68 1"/>
    <geom name="terrain_24" size="0.000304515 0.01 0.001" pos="0.0628605 0 0.00340108" quat="0.946176 0 -0.323652 0" type="box" conaffinity="1" rgba="0.72 0.72 0.68 1"/>
    <geom name="terrain_25" size="0.000304515 0.01 0.001" pos="0.063321 0 0.0037683" quat="0.941544 0 -0.33689 0" type="box" conaffinity="1" rgba="0.72 0.72 0.68 1"/>
    <geom name="terrain_26" size="0.000304515 0.01 0.001" pos="0.063771 0 0.00414829" quat="0.936727 0 -0.350061 0" type="box" conaffinity="1" rgba="0.72 0.72 0.68 1"/>
    <geom name="terrain_27" size="0.000304515 0.01 0.001" pos="0.0642102 0 0.00454075" quat="0.931725 0 -0.363164 0" type="box" conaffinity="1" rgba="0.72 0.72 0.68 1"/>
    <geom name="terrain_28" size="0.000304515 0.01 0.001" pos="0.0646382 0 0.00494537" quat="0.92654 0 -0.376195 0" type="box" conaffinity="1" rgba="0.72 0.72 0.68 1"/>
    <geom name="terrain_29" size="0.000304515 0.01 0.001" pos="0.0650546 0 0.00536184" quat="0.921173 0 -0.389153 0" type="box" conaffinity="1" rgba="0.72 0.72 0.68 1"/>
    <geom name="terrain_30" size="0.000304515 0.01 0.001" pos="0.0654592 0 0.00578983" quat="0.915625 0 -0.402033 0" type="box" conaffinity="1" rgba="0.72 0.72 0.68 1"/>
    <geom name="terrain_31" size="0.000304515 0.01 0.001" pos="0.0658517 0 0.00622899" quat="0.909897 0 -0.414835 0" type="box" conaffinity="1" rgba="0.72 0.72 0.68 1"/>
    <geom name="terrain_32" size="0.000304515 0.01 0.001" pos="0.0662317 0 0.00667899" quat="0.903989 0 -0.427555 0" type="box" conaffinity="1" rgba="0.72 0.72 0.68 1"/>
    <geom name="terrain_33" size="0.000304515 0.01 0.001" pos="0.0665989 0 0.00713947" quat="0.897904 0 -0.440191 0" type="box" conaffinity="1" rgba="0.72 0.72 0.68 1"/>
    <geom name="terrain_34" size="0.000304515 0.01 0.001" pos="0.0669531 0 0.00761006" quat="0.891642 0 -0.45274 0" type="box" conaffinity="1" rgba="0.72 0.72 0.68 1"/>
    <geom name="terrain_35" size="0.000304515 0.01 0.001" pos="0.0672939 0 0.00809041" quat="0.885205 0 -0.465201 0" type="box" conaffinity="1" rgba="0.72 0.72 0.68 1"/>
    <geom name="terrain_36" size="0.000304515 0.01 0.001" pos="0.0676211 0 0.00858012" quat="0.878594 0 -0.47757 0" type="box" conaffinity="1" rgba="0.72 0.72 0.68 1"/>
    <geom name="terrain_37" size="0.000304515 0.01 0.001" pos="0.0679345 0 0.00907882" quat="0.87181 0 -0.489844 0" type="box" conaffinity="1" rgba="0.72 0.72 0.68 1"/>
    <geom name="terrain_38" size="0.000304515 0.01 0.001" pos="0.0682337 0 0.00958611" quat="0.864854 0 -0.502023 0" type="box" conaffinity="1" rgba="0.72 0.72 0.68 1"/>
    <geom name="terrain_39" size="0.000304515 0.01 0.001" pos="0.0685186 0 0.0101016" quat="0.857729 0 -0.514103 0" type="box" conaffinity="1" rgba="0.72 0.72 0.68 1"/>
    <geom name="terrain_40" size="0.000304515 0.01 0.001" pos="0.0687889 0 0.0106249" quat="0.850434 0 -0.526081 0" type="box" conaffinity="1" rgba="0.72 0.72 0.68 1"/>
    <geom name="terrain_41" size="0.000304515 0.01 0.001" pos="0.0690445 0 0.0111555" quat="0.842973 0 -0.537957 0" type="box" conaffinity="1" rgba="0.72 0.72 0.68 1"/>
    <geom name="terrain_42" size="0.000304515 0.01 0.001" pos="0.069285 0 0.0116931" quat="0.835345 0 -0.549726 0" type="box" conaffinity="1" rgba="0.72 0.72 0.68 1"/>
    <geom name="terrain_43" size="0.000304515 0.01 0.001" pos="0.0695104 0 0.0122373" quat="0.827553 0 -0.561387 0" type="box" conaffinity="1" rgba="0.72 0.72 0.68 1"/>
    <geom name="terrain_44" size="0.000304515 0.01 0.001" pos="0.0697205 0 0.0127875" quat="0.819599 0 -0.572938 0" type="box" conaffinity="1" rgba="0.72 0.72 0.68 1"/>
    <geom name="terrain_45" size="0.000304515 0.01 0.001" pos="0.069915 0 0.0133434" quat="0.811483 0 -0.584376 0" type="box" conaffinity="1" rgba="0.72 0.72 0.68 1"/>
    <geom name="terrain_46" size="0.000304515 0.01 0.001" pos="0.0700939 0 0.0139046" quat="0.803208 0 -0.595699 0" type="box" conaffinity="1" rgba="0.72 0.72 0.68 1"/>
    <geom name="terrain_47" size="0.000304515 0.01 0.001" pos="0.0702569 0 0.0144705" quat="0.794774 0 -0.606905 0" type="box" conaffinity="1" rgba="0.72 0.72 0.68 1"/>
    <geom name="terrain_48" size="0.000304515 0.01 0.001" pos="0.070404 0 0.0150409" quat="0.786184 0 -0.617992 0" type="box" conaffinity="1" rgba="0.72 0.72 0.68 1"/>
    <geom name="terrain_49" size="0.000304515 0.01 0.001" pos="0.0705351 0 0.0156151" quat="0.77744 0 -0.628957 0" type="box" conaffinity="1" rgba="0.72 0.72 0.68 1"/>
    <geom name="terrain_50" size="0.000304515 0.01 0.001" pos="0.07065 0 0.0161927" quat="0.768543 0 -0.639798 0" type="box" conaffinity="1" rgba="0.72 0.72 0.68 1"/>
    <geom name="terrain_51" size="0.000304515 0.01 0.001" pos="0.0707486 0 0.0167734" quat="0.759494 0 -0.650514 0" type="box" conaffinity="1" rgba="0.72 0.72 0.68 1"/>
    <geom name="terrain_52" size="0.000304515 0.01 0.001" pos="0.070831 0 0.0173566" quat="0.750297 0 -0.661101 0" type="box" conaffinity="1" rgba="0.72 0.72 0.68 1"/>
    <geom name="terrain_53" size="0.000304515 0.01 0.001" pos="0.0708969 0 0.0179418" quat="0.740951 0 -0.671559 0" type="box" conaffinity="1" rgba="0.72 0.72 0.68 1"/>
    <geom name="terrain_54" size="0.000304515 0.01 0.001" pos="0.0709464 0 0.0185287" quat="0.73146 0 -0.681884 0" type="box" conaffinity="1" rgba="0.72 0.72 0.68 1"/>
    <geom name="terrain_55" size="0.000304515 0.01 0.001" pos="0.0709794 0 0.0191168" quat="0.721825 0 -0.692076 0" type="box" conaffinity="1" rgba="0.72 0.72 0.68 1"/>
    <geom name="terrain_56" size="0.000304515 0.01 0.001" pos="0.070996 0 0.0197055" quat="0.712048 0 -0.702131 0" type="box" conaffinity="1" rgba="0.72 0.72 0.68 1"/>
    <geom name="terrain_57" size="0.2 0.01 0.001" pos="0.071 0 0.22" quat="0.707107 0 -0.707107 0" type="box" conaffinity="1" rgba="0.72 0.72 0.68 1"/>
    <camera name="side" quat="0.707107 0.707107 0 0" pos="0.04 -0.16 0.0087" fovy="30"/>
    <light name="sun" castshadow="false" pos="0.01 0 0.2" diffuse="0.8 0.8 0.8" type="directional"/>
    <body name="bar_0" pos="0.01 0 0.0037">
      <inertial pos="0 0 0" mass="0.000155" diaginertia="3.25339e-10 3.25339e-10 4.84375e-12"/>
      <joint name="root_x" type="slide" axis="1 0 0"/>
      <joint name="root_z" type="slide"/>
      <joint name="root_pitch" axis="0 1 0"/>
      <geom name="bar_0_geom" class="visual" size="0.00025 0.0025" quat="0 1 0 0" type="capsule" rgba="0.55 0.42 0.25 1"/>
      <site name="bar_0_top" pos="0 0 0.0025"/>
      <site name="bar_0_mid"/>
      <site name="bar_0_bottom" pos="0 0 -0.0025"/>
      <camera name="track" quat="0.707107 0.707107 0 0" pos="0.02 -0.09 0.004" mode="trackcom" fovy="30"/>
      <body name="leg_0" pos="0 0 -0.0025">
        <inertial pos="0 0 -0.0006" mass="5e-06" diaginertia="6.1e-13 6.1e-13 1e-14"/>
        <joint name="leg_0_lift" type="slide" range="-0.003 0.0012" armature="0.001"/>
        <geom name="leg_0_geom" class="visual" size="0.00018 0.00045" pos="0 0 -0.00045" type="capsule" rgba="0.35 0.3 0.2 1"/>
        <geom name="foot_0" class="foot" size="0.0003" pos="0 0 -0.0009"/>
        <site name="foot_0" pos="0 0 -0.0009"/>
      </body>
      <body name="bar_1" pos="0.00445 0 0">
        <inertial pos="0 0 0" mass="0.000155" diaginertia="3.25339e-10 3.25339e-10 4.84375e-12"/>
        <joint name="strut_1_hinge_posterior" armature="1e-09" pos="-0.00445 0 0" axis="0 1 0"/>
        <joint name="strut_1_slide" type="slide" range="-0.00356 0.00445" armature="1e-05" damping="0.5" axis="1 0 0"/>
        <joint name="strut_1_hinge_anterior" armature="1e-09" axis="0 1 0"/>
        <geom name="bar_1_geom" class="visual" size="0.00025 0.0025" quat="0 1 0 0" type="capsule" rgba="0.55 0.42 0.25 1"/>
        <site name="bar_1_top" pos="0 0 0.0025"/>
        <site name="bar_1_mid"/>
        <site name="bar_1_bottom" pos="0 0 -0.0025"/>
        <body name="leg_1" pos="0 0 -0.0025">
          <inertial pos="0 0 -0.0006" mass="5e-06" diaginertia="6.1e-13 6.1e-13 1e-14"/>
          <joint name="leg_1_lift" type="slide" range="-0.003 0.0012" armature="0.001"/>
          <geom name="leg_1_geom" class="visual" size="0.00018 0.00045" pos="0 0 -0.00045" type="capsule" rgba="0.35 0.3 0.2 1"/>
          <geom name="foot_1" class="foot" size="0.0003" pos="0 0 -0.0009"/>
          <site name="foot_1" pos="0 0 -0.0009"/>
        </body>
        <body name="bar_2" pos="0.00445 0 0">
          <inertial pos="0 0 0" mass="0.000155" diaginertia="3.25339e-10 3.25339e-10 4.84375e-12"/>
          <joint name="strut_2_hinge_posterior" armature="1e-09" pos="-0.00445 0 0" axis="0 1 0"/>
          <joint name="strut_2_slide" type="slide" range="-0.00356 0.00445" armature="1e-05" damping="0.5" axis="1 0 0"/>
          <joint name="strut_2_hinge_anterior" armature="1e-09" axis="0 1 0"/>
          <geom name="bar_2_geom" class="visual" size="0.00025 0.0025" quat="0 1 0 0" type="capsule" rgba="0.55 0.42 0.25 1"/>
          <site name="bar_2_top" pos="0 0 0.0025"/>
          <site name="bar_2_mid"/>
          <site name="bar_2_bottom" pos="0 0 -0.0025"/>
          <body name="leg_2" pos="0 0 -0.0025">
            <inertial pos="0 0 -0.0006" mass="5e-06" diaginertia="6.1e-13 6.1e-13 1e-14"/>
            <joint name="leg_2_lift" type="slide" range="-0.003 0.0012" armature="0.001"/>
            <geom name="leg_2_geom" class="visual" size="0.00018 0.00045" pos="0 0 -0.00045" type="capsule" rgba="0.35 0.3 0.2 1"/>
            <geom name="foot_2" class="foot" size="0.0003" pos="0 0 -0.0009"/>
            <site name="foot_2" pos="0 0 -0.0009"/>
          </body>
          <body name="bar_3" pos="0.00445 0 0">
            <inertial pos="0 0 0" mass="0.000155" diaginertia="3.25339e-10 3.25339e-10 4.84375e-12"/>
            <joint name="strut_3_hinge_posterior" armature="1e-09" pos="-0.00445 0 0" axis="0 1 0"/>
            <joint name="strut_3_slide" type="slide" range="-0.00356 0.00445" armature="1e-05" damping="0.5" axis="1 0 0"/>
            <joint name="strut_3_hinge_anterior" armature="1e-09" axis="0 1 0"/>
            <geom name="bar_3_geom" class="visual" size="0.00025 0.0025" quat="0 1 0 0" type="capsule" rgba="0.55 0.42 0.25 1"/>
            <site name="bar_3_top" pos="0 0 0.0025"/>
            <site name="bar_3_mid"/>
            <site name="bar_3_bottom" pos="0 0 -0.0025"/>
            <body name="leg_3" pos="0 0 -0.0025">
              <inertial pos="0 0 -0.0006" mass="5e-06" diaginertia="6.1e-13 6.1e-13 1e-14"/>
              <joint name="leg_3_lift" type="slide" range="-0.003 0.0012" armature="0.001"/>
              <geom name="leg_3_geom" class="visual" size="0.00018 0.00045" pos="0 0 -0.00045" type="capsule" rgba="0.35 0.3 0.2 1"/>
              <geom name="foot_3" class="foot" size="0.0003" pos="0 0 -0.0009"/>
              <site name="foot_3" pos="0 0 -0.0009"/>
            </body>
            <body name="bar_4" pos="0.00445 0 0">
              <inertial pos="0 0 0" mass="0.000155" diaginertia="3.25339e-10 3.25339e-10 4.84375e-12"/>
              <joint name="strut_4_hinge_posterior" armature="1e-09" pos="-0.00445 0 0" axis="0 1 0"/>
              <joint name="strut_4_slide" type="slide" range="-0.00356 0.00445" armature="1e-05" damping="0.5" axis="1 0 0"/>
              <joint name="strut_4_hinge_anterior" armature="1e-09" axis="0 1 0"/>
              <geom name="bar_4_geom" class="visual" size="0.00025 0.0025" quat="0 1 0 0" type="capsule" rgba="0.55 0.42 0.25 1"/>
              <site name="bar_4_top" pos="0 0 0.0025"/>
              <site name="bar_4_mid"/>
              <site name="bar_4_bottom" pos="0 0 -0.0025"/>
              <body name="leg_4" pos="0 0 -0.0025">
                <inertial pos="0 0 -0.0006" mass="5e-06" diaginertia="6.1e-13 6.1e-13 1e-14"/>
                <joint name="leg_4_lift" type="slide" range="-0.003 0.0012" armature="0.001"/>
                <geom name="leg_4_geom" class="visual" size="0.00018 0.00045" pos="0 0 -0.00045" type="capsule" rgba="0.35 0.3 0.2 1"/>
                <geom name="foot_4" class="foot" size="0.0003" pos="0 0 -0.0009"/>
                <site name="foot_4" pos="0 0 -0.0009"/>
              </body>
              <body name="bar_5" pos="0.00445 0 0">
                <inertial pos="0 0 0" mass="0.000155" diaginertia="3.25339e-10 3.25339e-10 4.84375e-12"/>
                <joint name="strut_5_hinge_posterior" armature="1e-09" pos="-0.00445 0 0" axis="0 1 0"/>
                <joint name="strut_5_slide" type="slide" range="-0.00356 0.00445" armature="1e-05" damping="0.5" axis="1 0 0"/>
                <joint name="strut_5_hinge_anterior" armature="1e-09" axis="0 1 0"/>
                <geom name="bar_5_geom" class="visual" size="0.00025 0.0025" quat="0 1 0 0" type="capsule" rgba="0.55 0.42 0.25 1"/>
                <site name="bar_5_top" pos="0 0 0.0025"/>
                <site name="bar_5_mid"/>
                <site name="bar_5_bottom" pos="0 0 -0.0025"/>
                <body name="leg_5" pos="0 0 -0.0025">
                  <inertial pos="0 0 -0.0006" mass="5e-06" diaginertia="6.1e-13 6.1e-13 1e-14"/>
                  <joint name="leg_5_lift" type="slide" range="-0.003 0.0012" armature="0.001"/>
                  <geom name="leg_5_geom" class="visual" size="0.00018 0.00045" pos="0 0 -0.00045" type="capsule" rgba="0.35 0.3 0.2 1"/>
                  <geom name="foot_5" class="foot" size="0.0003" pos="0 0 -0.0009"/>
                  <site name="foot_5" pos="0 0 -0.0009"/>
                </body>
                <body name="bar_6" pos="0.00445 0 0">
                  <inertial pos="0 0 0" mass="0.000155" diaginertia="3.25339e-10 3.25339e-10 4.84375e-12"/>
                  <joint name="strut_6_hinge_posterior" armature="1e-09" pos="-0.00445 0 0" axis="0 1 0"/>
                  <joint name="strut_6_slide" type="slide" range="-0.00356 0.00445" armature="1e-05" damping="0.5" axis="1 0 0"/>
                  <joint name="strut_6_hinge_anterior" armature="1e-09" axis="0 1 0"/>
                  <geom name="bar_6_geom" class="visual" size="0.00025 0.0025" quat="0 1 0 0" type="capsule" rgba="0.55 0.42 0.25 1"/>
                  <site name="bar_6_top" pos="0 0 0.0025"/>
                  <site name="bar_6_mid"/>
                  <site name="bar_6_bottom" pos="0 0 -0.0025"/>
                  <body name="leg_6" pos="0 0 -0.0025">
                    <inertial pos="0 0 -0.0006" mass="5e-06" diaginertia="6.1e-13 6.1e-13 1e-14"/>
                    <joint name="leg_6_lift" type="slide" range="-0.003 0.0012" armature="0.001"/>
                    <geom name="leg_6_geom" class="visual" size="0.00018 0.00045" pos="0 0 -0.00045" type="capsule" rgba="0.35 0.3 0.2 1"/>
                    <geom name="foot_6" class="foot" size="0.0003" pos="0 0 -0.0009"/>
                    <site name="foot_6" pos="0 0 -0.0009"/>
                  </body>
                  <body name="bar_7" pos="0.00445 0 0">
                    <inertial pos="0 0 0" mass="0.000155" diaginertia="3.25339e-10 3.25339e-10 4.84375e-12"/>
                    <joint name="strut_7_hinge_posterior" armature="1e-09" pos="-0.00445 0 0" axis="0 1 0"/>
                    <joint name="strut_7_slide" type="slide" range="-0.00356 0.00445" armature="1e-05" damping="0.5" axis="1 0 0"/>
                    <joint name="strut_7_hinge_anterior" armature="1e-09" axis="0 1 0"/>
                    <geom name="bar_7_geom" class="visual" size="0.00025 0.0025" quat="0 1 0 0" type="capsule" rgba="0.55 0.42 0.25 1"/>
                    <site name="bar_7_top" pos="0 0 0.0025"/>
                    <site name="bar_7_mid"/>
                    <site name="bar_7_bottom" pos="0 0 -0.0025"/>
                    <body name="leg_7" pos="0 0 -0.0025">
                      <inertial pos="0 0 -0.0006" mass="5e-06" diaginertia="6.1e-13 6.1e-13 1e-14"/>
                      <joint name="leg_7_lift" type="slide" range="-0.003 0.0012" armature="0.001"/>
                      <geom name="leg_7_geom" class="visual" size="0.00018 0.00045" pos="0 0 -0.00045" type="capsule" rgba="0.35 0.3 0.2 1"/>
                      <geom name="foot_7" class="foot" size="0.0003" pos="0 0 -0.0009"/>
                      <site name="foot_7" pos="0 0 -0.0009"/>
                    </body>
                    <body name="bar_8" pos="0.00445 0 0">
                      <inertial pos="0 0 0" mass="0.000155" diaginertia="3.25339e-10 3.25339e-10 4.84375e-12"/>
                      <joint name="strut_8_hinge_posterior" armature="1e-09" pos="-0.00445 0 0" axis="0 1 0"/>
                      <joint name="strut_8_slide" type="slide" range="-0.00356 0.00445" armature="1e-05" damping="0.5" axis="1 0 0"/>
                      <joint name="strut_8_hinge_anterior" armature="1e-09" axis="0 1 0"/>
                      <geom name="bar_8_geom" class="visual" size="0.00025 0.0025" quat="0 1 0 0" type="capsule" rgba="0.55 0.42 0.25 1"/>
                      <site name="bar_8_top" pos="0 0 0.0025"/>
                      <site name="bar_8_mid"/>
                      <site name="bar_8_bottom" pos="0 0 -0.0025"/>
                      <body name="leg_8" pos="0 0 -0.0025">
                        <inertial pos="0 0 -0.0006" mass="5e-06" diaginertia="6.1e-13 6.1e-13 1e-14"/>
                        <joint name="leg_8_lift" type="slide" range="-0.003 0.0012" armature="0.001"/>
                        <geom name="leg_8_geom" class="visual" size="0.00018 0.00045" pos="0 0 -0.00045" type="capsule" rgba="0.35 0.3 0.2 1"/>
                        <geom name="foot_8" class="foot" size="0.0003" pos="0 0 -0.0009"/>
                        <site name="foot_8" pos="0 0 -0.0009"/>
                      </body>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="grip_0_anchor" pos="0 0 -1" mocap="true">
      <site name="grip_0_anchor"/>
    </body>
    <body name="grip_1_anchor" pos="0 0 -1" mocap="true">
      <site name="grip_1_anchor"/>
    </body>
    <body name="grip_2_anchor" pos="0 0 -1" mocap="true">
      <site name="grip_2_anchor"/>
    </body>
    <body name="grip_3_anchor" pos="0 0 -1" mocap="true">
      <site name="grip_3_anchor"/>
    </body>
    <body name="grip_4_anchor" pos="0 0 -1" mocap="true">
      <site name="grip_4_anchor"/>
    </body>
    <body name="grip_5_anchor" pos="0 0 -1" mocap="true">
      <site name="grip_5_anchor"/>
    </body>
    <body name="grip_6_anchor" pos="0 0 -1" mocap="true">
      <site name="grip_6_anchor"/>
    </body>
    <body name="grip_7_anchor" pos="0 0 -1" mocap="true">
      <site name="grip_7_anchor"/>
    </body>
    <body name="grip_8_anchor" pos="0 0 -1" mocap="true">
      <site name="grip_8_anchor"/>
    </body>
  </worldbody>

  <tendon>
    <spatial name="cable_1_top" actuatorfrclimited="true" actuatorfrcrange="-0.5 0" rgba="0.85 0.15 0.15 1" springlength="0.00445">
      <site site="bar_0_top"/>
      <site site="bar_1_top"/>
    </spatial>
    <spatial name="cable_1_bottom" actuatorfrclimited="true" actuatorfrcrange="-0.5 0" rgba="0.85 0.15 0.15 1" springlength="0.00445">
      <site site="bar_0_bottom"/>
      <site site="bar_1_bottom"/>
    </spatial>
    <spatial name="strut_1" width="0.0002" rgba="0.15 0.35 0.85 1" springlength="0.00445">
      <site site="bar_0_mid"/>
      <site site="bar_1_mid"/>
    </spatial>
    <fixed name="shear_1" damping="1e-06" springlength="0">
      <joint joint="strut_1_hinge_posterior" coef="0.5"/>
      <joint joint="strut_1_hinge_anterior" coef="-0.5"/>
    </fixed>
    <spatial name="cable_2_top" actuatorfrclimited="true" actuatorfrcrange="-0.5 0" rgba="0.85 0.15 0.15 1" springlength="0.00445">
      <site site="bar_1_top"/>
      <site site="bar_2_top"/>
    </spatial>
    <spatial name="cable_2_bottom" actuatorfrclimited="true" actuatorfrcrange="-0.5 0" rgba="0.85 0.15 0.15 1" springlength="0.00445">
      <site site="bar_1_bottom"/>
      <site site="bar_2_bottom"/>
    </spatial>
    <spatial name="strut_2" width="0.0002" rgba="0.15 0.35 0.85 1" springlength="0.00445">
      <site site="bar_1_mid"/>
      <site site="bar_2_mid"/>
    </spatial>
    <fixed name="shear_2" damping="1e-06" springlength="0">
      <joint joint="strut_2_hinge_posterior" coef="0.5"/>
      <joint joint="strut_2_hinge_anterior" coef="-0.5"/>
    </fixed>
    <spatial name="cable_3_top" actuatorfrclimited="true" actuatorfrcrange="-0.5 0" rgba="0.85 0.15 0.15 1" springlength="0.00445">
      <site site="bar_2_top"/>
      <site site="bar_3_top"/>
    </spatial>
    <spatial name="cable_3_bottom" actuatorfrclimited="true" actuatorfrcrange="-0.5 0" rgba="0.85 0.15 0.15 1" springlength="0.00445">
      <site site="bar_2_bottom"/>
      <site site="bar_3_bottom"/>
    </spatial>
    <spatial name="strut_3" width="0.0002" rgba="0.15 0.35 0.85 1" springlength="0.00445">
      <site site="bar_2_mid"/>
      <site site="bar_3_mid"/>
    </spatial>
    <fixed name="shear_3" damping="1e-06" springlength="0">
      <joint joint="strut_3_hinge_posterior" coef="0.5"/>
      <joint joint="strut_3_hinge_anterior" coef="-0.5"/>
    </fixed>
    <spatial name="cable_4_top" actuatorfrclimited="true" actuatorfrcrange="-0.5 0" rgba="0.85 0.15 0.15 1" springlength="0.00445">
      <site site="bar_3_top"/>
      <site site="bar_4_top"/>
    </spatial>
    <spatial name="cable_4_bottom" actuatorfrclimited="true" actuatorfrcrange="-0.5 0" rgba="0.85 0.15 0.15 1" springlength="0.00445">
      <site site="bar_3_bottom"/>
      <site site="bar_4_bottom"/>
    </spatial>
    <spatial name="strut_4" width="0.0002" rgba="0.15 0.35 0.85 1" springlength="0.00445">
      <site site="bar_3_mid"/>
      <site site="bar_4_mid"/>
    </spatial>
    <fixed name="shear_4" damping="1e-06" springlength="0">
      <joint joint="strut_4_hinge_posterior" coef="0.5"/>
      <joint joint="strut_4_hinge_anterior" coef="-0.5"/>
    </fixed>
    <spatial name="cable_5_top" actuatorfrclimited="true" actuatorfrcrange="-0.5 0" rgba="0.85 0.15 0.15 1" springlength="0.00445">
      <site site="bar_4_top"/>
      <site site="bar_5_top"/>
    </spatial>
    <spatial name="cable_5_bottom" actuatorfrclimited="true" actuatorfrcrange="-0.5 0" rgba="0.85 0.15 0.15 1" springlength="0.00445">
      <site site="bar_4_bottom"/>
      <site site="bar_5_bottom"/>
    </spatial>
    <spatial name="strut_5" width="0.0002" rgba="0.15 0.35 0.85 1" springlength="0.00445">
      <site site="bar_4_mid"/>
      <site site="bar_5_mid"/>
    </spatial>
    <fixed name="shear_5" damping="1e-06" springlength="0">
      <joint joint="strut_5_hinge_posterior" coef="0.5"/>
      <joint joint="strut_5_hinge_anterior" coef="-0.5"/>
    </fixed>
    <spatial name="cable_6_top" actuatorfrclimited="true" actuatorfrcrange="-0.5 0" rgba="0.85 0.15 0.15 1" springlength="0.00445">
      <site site="bar_5_top"/>
      <site site="bar_6_top"/>
    </spatial>
    <spatial name="cable_6_bottom" actuatorfrclimited="true" actuatorfrcrange="-0.5 0" rgba="0.85 0.15 0.15 1" springlength="0.00445">
      <site site="bar_5_bottom"/>
      <site site="bar_6_bottom"/>
    </spatial>
    <spatial name="strut_6" width="0.0002" rgba="0.15 0.35 0.85 1" springlength="0.00445">
      <site site="bar_5_mid"/>
      <site site="bar_6_mid"/>
    </spatial>
    <fixed name="shear_6" damping="1e-06" springlength="0">
      <joint joint="strut_6_hinge_posterior" coef="0.5"/>
      <joint joint="strut_6_hinge_anterior" coef="-0.5"/>
    </fixed>
    <spatial name="cable_7_top" actuatorfrclimited="true" actuatorfrcrange="-0.5 0" rgba="0.85 0.15 0.15 1" springlength="0.00445">
      <site site="bar_6_top"/>
      <site site="bar_7_top"/>
    </spatial>
    <spatial name="cable_7_bottom" actuatorfrclimited="true" actuatorfrcrange="-0.5 0" rgba="0.85 0.15 0.15 1" springlength="0.00445">
      <site site="bar_6_bottom"/>
      <site site="bar_7_bottom"/>
    </spatial>
    <spatial name="strut_7" width="0.0002" rgba="0.15 0.35 0.85 1" springlength="0.00445">
      <site site="bar_6_mid"/>
      <site site="bar_7_mid"/>
    </spatial>
    <fixed name="shear_7" damping="1e-06" springlength="0">
      <joint joint="strut_7_hinge_posterior" coef="0.5"/>
      <joint joint="strut_7_hinge_anterior" coef="-0.5"/>
    </fixed>
    <spatial name="cable_8_top" actuatorfrclimited="true" actuatorfrcrange="-0.5 0" rgba="0.85 0.15 0.15 1" springlength="0.00445">
      <site site="bar_7_top"/>
      <site site="bar_8_top"/>
    </spatial>
    <spatial name="cable_8_bottom" actuatorfrclimited="true" actuatorfrcrange="-0.5 0" rgba="0.85 0.15 0.15 1" springlength="0.00445">
      <site site="bar_7_bottom"/>
      <site site="bar_8_bottom"/>
    </spatial>
    <spatial name="strut_8" width="0.0002" rgba="0.15 0.35 0.85 1" springlength="0.00445">
      <site site="bar_7_mid"/>
      <site site="bar_8_mid"/>
    </spatial>
    <fixed name="shear_8" damping="1e-06" springlength="0">
      <joint joint="strut_8_hinge_posterior" coef="0.5"/>
      <joint joint="strut_8_hinge_anterior" coef="-0.5"/>
    </fixed>
  </tendon>

  <equality>
    <connect name="grip_0" site1="foot_0" site2="grip_0_anchor" active="false"/>
    <connect name="grip_1" site1="foot_1" site2="grip_1_anchor" active="false"/>
    <connect name="grip_2" site1="foot_2" site2="grip_2_anchor" active="false"/>
    <connect name="grip_3" site1="foot_3" site2="grip_3_anchor" active="false"/>
    <connect name="grip_4" site1="foot_4" site2="grip_4_anchor" active="false"/>
    <connect name="grip_5" site1="foot_5" site2="grip_5_anchor" active="false"/>
    <connect name="grip_6" site1="foot_6" site2="grip_6_anchor" active="false"/>
    <connect name="grip_7" site1="foot_7" site2="grip_7_anchor" active="false"/>
    <connect name="grip_8" site1="foot_8" site2="grip_8_anchor" active="false"/>
  </equality>

  <actuator>
    <general name="cable_1_top" tendon="cable_1_top" ctrlrange="-0.5 0" biastype="affine" biasprm="0 0 -0.5"/>
    <general name="cable_1_bottom" tendon="cable_1_bottom" ctrlrange="-0.5 0" biastype="affine" biasprm="0 0 -0.5"/>
    <general name="cable_2_top" tendon="cable_2_top" ctrlrange="-0.5 0" biastype="affine" biasprm="0 0 -0.5"/>
    <general name="cable_2_bottom" tendon="cable_2_bottom" ctrlrange="-0.5 0" biastype="affine" biasprm="0 0 -0.5"/>
    <general name="cable_3_top" tendon="cable_3_top" ctrlrange="-0.5 0" biastype="affine" biasprm="0 0 -0.5"/>
    <general name="cable_3_bottom" tendon="cable_3_bottom" ctrlrange="-0.5 0" biastype="affine" biasprm="0 0 -0.5"/>
    <general name="cable_4_top" tendon="cable_4_top" ctrlrange="-0.5 0" biastype="affine" biasprm="0 0 -0.5"/>
    <general name="cable_4_bottom" tendon="cable_4_bottom" ctrlrange="-0.5 0" biastype="affine" biasprm="0 0 -0.5"/>
    <general name="cable_5_top" tendon="cable_5_top" ctrlrange="-0.5 0" biastype="affine" biasprm="0 0 -0.5"/>
    <general name="cable_5_bottom" tendon="cable_5_bottom" ctrlrange="-0.5 0" biastype="affine" biasprm="0 0 -0.5"/>
    <general name="cable_6_top" tendon="cable_6_top" ctrlrange="-0.5 0" biastype="affine" biasprm="0 0 -0.5"/>
    <general name="cable_6_bottom" tendon="cable_6_bottom" ctrlrange="-0.5 0" biastype="affine" biasprm="0 0 -0.5"/>
    <general name="cable_7_top" tendon="cable_7_top" ctrlrange="-0.5 0" biastype="affine" biasprm="0 0 -0.5"/>
    <general name="cable_7_bottom" tendon="cable_7_bottom" ctrlrange="-0.5 0" biastype="affine" biasprm="0 0 -0.5"/>
    <general name="cable_8_top" tendon="cable_8_top" ctrlrange="-0.5 0" biastype="affine" biasprm="0 0 -0.5"/>
    <general name="cable_8_bottom" tendon="cable_8_bottom" ctrlrange="-0.5 0" biastype="affine" biasprm="0 0 -0.5"/>
    <general name="strut_1_slide" joint="strut_1_slide" ctrlrange="0 0.8"/>
    <general name="strut_2_slide" joint="strut_2_slide" ctrlrange="0 0.8"/>
    <general name="strut_3_slide" joint="strut_3_slide" ctrlrange="0 0.8"/>
    <general name="strut_4_slide" joint="strut_4_slide" ctrlrange="0 0.8"/>
    <general name="strut_5_slide" joint="strut_5_slide" ctrlrange="0 0.8"/>
    <general name="strut_6_slide" joint="strut_6_slide" ctrlrange="0 0.8"/>
    <general name="strut_7_slide" joint="strut_7_slide" ctrlrange="0 0.8"/>
    <general name="strut_8_slide" joint="strut_8_slide" ctrlrange="0 0.8"/>
    <general name="shear_1" tendon="shear_1" ctrllimited="false"/>
    <general name="shear_2" tendon="shear_2" ctrllimited="false"/>
    <general name="shear_3" tendon="shear_3" ctrllimited="false"/>
    <general name="shear_4" tendon="shear_4" ctrllimited="false"/>
    <general name="shear_5" tendon="shear_5" ctrllimited="false"/>
    <general name="shear_6" tendon="shear_6" ctrllimited="false"/>
    <general name="shear_7" tendon="shear_7" ctrllimited="false"/>
    <general name="shear_8" tendon="shear_8" ctrllimited="false"/>
    <general name="leg_0_lift" joint="leg_0_lift" ctrlrange="-0.003 0.0012" input="pos" biastype="affine" gainprm="20" biasprm="0 -20 -0.25"/>
    <general name="leg_1_lift" joint="leg_1_lift" ctrlrange="-0.003 0.0012" input="pos" biastype="affine" gainprm="20" biasprm="0 -20 -0.25"/>
    <general name="leg_2_lift" joint="leg_2_lift" ctrlrange="-0.003 0.0012" input="pos" biastype="affine" gainprm="20" biasprm="0 -20 -0.25"/>
    <general name="leg_3_lift" joint="leg_3_lift" ctrlrange="-0.003 0.0012" input="pos" biastype="affine" gainprm="20" biasprm="0 -20 -0.25"/>
    <general name="leg_4_lift" joint="leg_4_lift" ctrlrange="-0.003 0.0012" input="pos" biastype="affine" gainprm="20" biasprm="0 -20 -0.25"/>
    <general name="leg_5_lift" joint="leg_5_lift" ctrlrange="-0.003 0.0012" input="pos" biastype="affine" gainprm="20" biasprm="0 -20 -0.25"/>
    <general name="leg_6_lift" joint="leg_6_lift" ctrlrange="-0.003 0.0012" input="pos" biastype="affine" gainprm="20" biasprm="0 -20 -0.25"/>
    <general name="leg_7_lift" joint="leg_7_lift" ctrlrange="-0.003 0.0012" input="pos" biastype="affine" gainprm="20" biasprm="0 -20 -0.25"/>
    <general name="leg_8_lift" joint="leg_8_lift" ctrlrange="-0.003 0.0012" input="pos" biastype="affine" gainprm="20" biasprm="0 -20 -0.25"/>
  </actuator>

  <sensor>

    <tendonpos tendon="cable_1_top" name="cable_1_top_length"/>

    <tendonvel tendon="cable_1_top" name="cable_1_top_velocity"/>

    <tendonpos tendon="cable_1_bottom" name="cable_1_bottom_length"/>

    <tendonvel tendon="cable_1_bottom" name="cable_1_bottom_velocity"/>

    <tendonpos tendon="strut_1" name="strut_1_length"/>

    <tendonvel tendon="strut_1" name="strut_1_velocity"/>

    <tendonpos tendon="cable_2_top" name="cable_2_top_length"/>

    <tendonvel tendon="cable_2_top" name="cable_2_top_velocity"/>

    <tendonpos tendon="cable_2_bottom" name="cable_2_bottom_length"/>

    <tendonvel tendon="cable_2_bottom" name="cable_2_bottom_velocity"/>

    <tendonpos tendon="strut_2" name="strut_2_length"/>

    <tendonvel tendon="strut_2" name="strut_2_velocity"/>

    <tendonpos tendon="cable_3_top" name="cable_3_top_length"/>

    <tendonvel tendon="cable_3_top" name="cable_3_top_velocity"/>

    <tendonpos tendon="cable_3_bottom" name="cable_3_bottom_length"/>

    <tendonvel tendon="cable_3_bottom" name="cable_3_bottom_velocity"/>

    <tendonpos tendon="strut_3" name="strut_3_length"/>

    <tendonvel tendon="strut_3" name="strut_3_velocity"/>

    <tendonpos tendon="cable_4_top" name="cable_4_top_length"/>

    <tendonvel tendon="cable_4_top" name="cable_4_top_velocity"/>

    <tendonpos tendon="cable_4_bottom" name="cable_4_bottom_length"/>

    <tendonvel tendon="cable_4_bottom" name="cable_4_bottom_velocity"/>

    <tendonpos tendon="strut_4" name="strut_4_length"/>

    <tendonvel tendon="strut_4" name="strut_4_velocity"/>

    <tendonpos tendon="cable_5_top" name="cable_5_top_length"/>

    <tendonvel tendon="cable_5_top" name="cable_5_top_velocity"/>

    <tendonpos tendon="cable_5_bottom" name="cable_5_bottom_length"/>

    <tendonvel tendon="cable_5_bottom" name="cable_5_bottom_velocity"/>

    <tendonpos tendon="strut_5" name="strut_5_length"/>

    <tendonvel tendon="strut_5" name="strut_5_velocity"/>

    <tendonpos tendon="cable_6_top" name="cable_6_top_length"/>

    <tendonvel tendon="cable_6_top" name="cable_6_top_velocity"/>

    <tendonpos tendon="cable_6_bottom" name="cable_6_bottom_length"/>

    <tendonvel tendon="cable_6_bottom" name="cable_6_bottom_velocity"/>

    <tendonpos tendon="strut_6" name="strut_6_length"/>

    <tendonvel tendon="strut_6" name="strut_6_velocity"/>

    <tendonpos tendon="cable_7_top" name="cable_7_top_length"/>

    <tendonvel tendon="cable_7_top" name="cable_7_top_velocity"/>

    <tendonpos tendon="cable_7_bottom" name="cable_7_bottom_length"/>

    <tendonvel tendon="cable_7_bottom" name="cable_7_bottom_velocity"/>

    <tendonpos tendon="strut_7" name="strut_7_length"/>

    <tendonvel tendon="strut_7" name="strut_7_velocity"/>

    <tendonpos tendon="cable_8_top" name="cable_8_top_length"/>

    <tendonvel tendon="cable_8_top" name="cable_8_top_velocity"/>

    <tendonpos tendon="cable_8_bottom" name="cable_8_bottom_length"/>

    <tendonvel tendon="cable_8_bottom" name="cable_8_bottom_velocity"/>

    <tendonpos tendon="strut_8" name="strut_8_length"/>

    <tendonvel tendon="strut_8" name="strut_8_velocity"/>
    <contact geom1="foot_0" body2="world" name="foot_0_touch"/>
    <contact geom1="foot_1" body2="world" name="foot_1_touch"/>
    <contact geom1="foot_2" body2="world" name="foot_2_touch"/>
    <contact geom1="foot_3" body2="world" name="foot_3_touch"/>
    <contact geom1="foot_4" body2="world" name="foot_4_touch"/>
    <contact geom1="foot_5" body2="world" name="foot_5_touch"/>
    <contact geom1="foot_6" body2="world" name="foot_6_touch"/>
    <contact geom1="foot_7" body2="world" name="foot_7_touch"/>
    <contact geom1="foot_8" body2="world" name="foot_8_touch"/>
  </sensor>
</mujoco>
