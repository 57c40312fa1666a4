<!-- natgrad's 7-DOF humanoid right arm, joints named in the SL convention of the robot DB
     (shoulder SFE, SAA, HR; elbow EB; wrist WR, WFE, WAA). Frame: x forward, y left, z up;
     the shoulder at the origin; q = 0 is the arm hanging straight down, palm facing in.

     Segments for a 1.80 m, 75 kg adult from the anthropometric table of D. A. Winter,
     Biomechanics and Motor Control of Human Movement, 4th ed., Wiley 2009, Table 4.1
     (Dempster's data): upper arm 0.186 H and 0.028 M, forearm 0.146 H and 0.016 M, hand
     0.108 H and 0.006 M, giving 0.335 m / 2.10 kg, 0.263 m / 1.20 kg, 0.194 m / 0.45 kg.
     Joint ranges: the average active ranges of the American Academy of Orthopaedic Surgeons,
     Joint Motion: Method of Measuring and Recording, 1965: shoulder flexion 180°, extension
     60°, abduction 180°, adduction 50°, internal rotation 70°, external rotation 90°; elbow
     flexion 150°; forearm pronation 80°, supination 80°; wrist flexion 80°, extension 70°,
     radial deviation 20°, ulnar deviation 30°. Signs: + is flexion, abduction, internal
     rotation, elbow flexion, pronation, wrist flexion and ulnar deviation.
     Torque limits (motor ctrlrange, N·m) are this model's choice, of human scale: 80 at the
     shoulder's two large axes, 40 for humeral rotation, 60 at the elbow, 10–15 at the wrist.
     The forearm's pronation axis WR sits at the wrist with the other wrist joints, so the
     three wrist joints share the hand's body; the kinematics are those of the human arm. -->
<mujoco model="natgrad_humanoid_arm">
  <compiler angle="degree" autolimits="true"/>
  <option timestep="0.001" gravity="0 0 -9.81"/>
  <default>
    <joint type="hinge" damping="0.05" armature="0.005"/>
    <geom type="capsule" contype="0" conaffinity="0"/>
  </default>
  <worldbody>
    <body name="upper_arm" pos="0 0 0">
      <joint name="SFE" axis="0 -1 0" range="-60 180"/>
      <joint name="SAA" axis="-1 0 0" range="-50 180"/>
      <joint name="HR" axis="0 0 1" range="-90 70"/>
      <geom name="upper_arm" fromto="0 0 0 0 0 -0.335" size="0.045" mass="2.10"/>
      <body name="forearm" pos="0 0 -0.335">
        <joint name="EB" axis="0 -1 0" range="0 150"/>
        <geom name="forearm" fromto="0 0 0 0 0 -0.263" size="0.035" mass="1.20"/>
        <body name="hand" pos="0 0 -0.263">
          <joint name="WR" axis="0 0 1" range="-80 80"/>
          <joint name="WFE" axis="1 0 0" range="-70 80"/>
          <joint name="WAA" axis="0 1 0" range="-20 30"/>
          <geom name="hand" fromto="0 0 0 0 0 -0.194" size="0.025" mass="0.45"/>
          <site name="hand" pos="0 0 -0.097"/>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <motor name="SFE" joint="SFE" ctrlrange="-80 80"/>
    <motor name="SAA" joint="SAA" ctrlrange="-80 80"/>
    <motor name="HR" joint="HR" ctrlrange="-40 40"/>
    <motor name="EB" joint="EB" ctrlrange="-60 60"/>
    <motor name="WR" joint="WR" ctrlrange="-10 10"/>
    <motor name="WFE" joint="WFE" ctrlrange="-15 15"/>
    <motor name="WAA" joint="WAA" ctrlrange="-15 15"/>
  </actuator>
</mujoco>
