<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="auv_fmu" guid="{5569b665-c0c2-846d-8e41-5a1e1116290c}"
  description="LAUV 6-DOF autonomous underwater vehicle with 3D waypoint guidance (Serret-Frenet errors, line of sight), ocean current and PI/PID autopilots, after Havenstrom et al. (2021)"
  author="auv-fmu developers" version="0.1.0" license="MIT" generationTool="auv-fmu 0.1.0 (Rust, fmu-pack)" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="auv_fmu" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1"/>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
    <Unit name="rad"><BaseUnit rad="1"/><DisplayUnit name="deg" factor="57.29577951308232"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
    <Unit name="rad/s"><BaseUnit rad="1" s="-1"/><DisplayUnit name="deg/s" factor="57.29577951308232"/></Unit>
    <Unit name="1/s"><BaseUnit s="-1"/></Unit>
    <Unit name="s/m"><BaseUnit m="-1" s="1"/></Unit>
    <Unit name="1/m"><BaseUnit m="-1"/></Unit>
    <Unit name="1/rad"><BaseUnit rad="-1"/></Unit>
    <Unit name="1/(rad.s)"><BaseUnit rad="-1" s="-1"/></Unit>
    <Unit name="s/rad"><BaseUnit rad="-1" s="1"/></Unit>
    <Unit name="kg"><BaseUnit kg="1"/></Unit>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>
    <Unit name="m/s2"><BaseUnit m="1" s="-2"/></Unit>
    <Unit name="m2"><BaseUnit m="2"/></Unit>
    <Unit name="kg/m3"><BaseUnit kg="1" m="-3"/></Unit>
    <Unit name="kg/s"><BaseUnit kg="1" s="-1"/></Unit>
    <Unit name="kg/m"><BaseUnit kg="1" m="-1"/></Unit>
    <Unit name="kg.m"><BaseUnit kg="1" m="1"/></Unit>
    <Unit name="kg.m/s"><BaseUnit kg="1" m="1" s="-1"/></Unit>
    <Unit name="kg.m2"><BaseUnit kg="1" m="2"/></Unit>
    <Unit name="kg.m2/s"><BaseUnit kg="1" m="2" s="-1"/></Unit>
    <Unit name="m/sqrt(s)"/>
    <Unit name="rad/sqrt(s)"/>
    <Unit name="m/s/sqrt(s)"/>
    <Unit name="rad/s/sqrt(s)"/>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Initialization, path completion and other events"/>
    <Category name="logStatusWarning" description="Calls that returned fmi2Warning"/>
    <Category name="logStatusDiscard" description="Calls that returned fmi2Discard"/>
    <Category name="logStatusError" description="Calls that returned fmi2Error"/>
    <Category name="logStatusFatal" description="Calls that returned fmi2Fatal"/>
    <Category name="logAll" description="Every message"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="110" stepSize="0.2"/>
  <ModelVariables>
    <!-- 1 -->
    <ScalarVariable name="n" valueReference="1" causality="input" variability="continuous" description="Thrust command in [0, 1]; surge force T = vehicle.thrust_max n (14 n N). Clamped. Ignored while autopilot.surge is on (a warning is logged once)">
      <Real unit="1" start="0"/>
    </ScalarVariable>
    <!-- 2 -->
    <ScalarVariable name="delta_r" valueReference="2" causality="input" variability="continuous" description="Rudder angle command in [-pi/6, pi/6]; positive turns the vehicle to port (psi decreases). Clamped. Ignored while autopilot.rudder is on (a warning is logged once)">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <!-- 3 -->
    <ScalarVariable name="delta_s" valueReference="3" causality="input" variability="continuous" description="Elevator (stern plane) angle command in [-pi/6, pi/6]; positive pitches the nose down and dives. Clamped. Ignored while autopilot.elevator is on (a warning is logged once)">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <!-- 4 -->
    <ScalarVariable name="current_north" valueReference="4" causality="input" variability="continuous" description="Ocean current, north component (NED), added to the built-in current model">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- 5 -->
    <ScalarVariable name="current_east" valueReference="5" causality="input" variability="continuous" description="Ocean current, east component (NED), added to the built-in current model">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- 6 -->
    <ScalarVariable name="current_down" valueReference="6" causality="input" variability="continuous" description="Ocean current, down component (NED), added to the built-in current model">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- 7 -->
    <ScalarVariable name="u_d_cmd" valueReference="7" causality="input" variability="continuous" description="Surge-speed setpoint of the surge PI while setpoint.surge_external is on (otherwise u_d); also the desired speed of the observations' surge error">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- 8 -->
    <ScalarVariable name="chi_d_cmd" valueReference="8" causality="input" variability="continuous" description="Course setpoint of the rudder PID while setpoint.course_external is on (otherwise the line-of-sight course); output as chi_d and used by the observations' course error">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <!-- 9 -->
    <ScalarVariable name="upsilon_d_cmd" valueReference="9" causality="input" variability="continuous" description="Elevation setpoint of the elevator PID while setpoint.elevation_external is on (otherwise the line-of-sight elevation); positive climbs; output as upsilon_d and used by the observations' elevation error">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <!-- 10 -->
    <ScalarVariable name="x" valueReference="100" causality="output" variability="continuous" initial="calculated" description="North position of the CO (NED); the truth (the sensors' report is measured.*)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 11 -->
    <ScalarVariable name="y" valueReference="101" causality="output" variability="continuous" initial="calculated" description="East position of the CO (NED); the truth (the sensors' report is measured.*)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 12 -->
    <ScalarVariable name="z" valueReference="102" causality="output" variability="continuous" initial="calculated" description="Depth of the CO (NED, down positive); the truth (the sensors' report is measured.*)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 13 -->
    <ScalarVariable name="phi" valueReference="103" causality="output" variability="continuous" initial="calculated" description="Roll angle, wrapped to [-pi, pi); the truth (the sensors' report is measured.*)">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- 14 -->
    <ScalarVariable name="theta" valueReference="104" causality="output" variability="continuous" initial="calculated" description="Pitch angle, wrapped to [-pi, pi); the truth (the sensors' report is measured.*)">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- 15 -->
    <ScalarVariable name="psi" valueReference="105" causality="output" variability="continuous" initial="calculated" description="Yaw angle (heading), wrapped to [-pi, pi); the truth (the sensors' report is measured.*)">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- 16 -->
    <ScalarVariable name="u_r" valueReference="106" causality="output" variability="continuous" initial="calculated" description="Surge velocity relative to the water; the truth (the sensors' report is measured.*)">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 17 -->
    <ScalarVariable name="v_r" valueReference="107" causality="output" variability="continuous" initial="calculated" description="Sway velocity relative to the water; the truth (the sensors' report is measured.*)">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 18 -->
    <ScalarVariable name="w_r" valueReference="108" causality="output" variability="continuous" initial="calculated" description="Heave velocity relative to the water; the truth (the sensors' report is measured.*)">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 19 -->
    <ScalarVariable name="p" valueReference="109" causality="output" variability="continuous" initial="calculated" description="Roll rate; the truth (the sensors' report is measured.*)">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- 20 -->
    <ScalarVariable name="q" valueReference="110" causality="output" variability="continuous" initial="calculated" description="Pitch rate; the truth (the sensors' report is measured.*)">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- 21 -->
    <ScalarVariable name="r" valueReference="111" causality="output" variability="continuous" initial="calculated" description="Yaw rate; the truth (the sensors' report is measured.*)">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- 22 -->
    <ScalarVariable name="rudder" valueReference="112" causality="output" variability="continuous" initial="calculated" description="Actual rudder angle, after the fin lag and the fin rate limit">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- 23 -->
    <ScalarVariable name="elevator" valueReference="113" causality="output" variability="continuous" initial="calculated" description="Actual elevator angle, after the fin lag and the fin rate limit">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- 24 -->
    <ScalarVariable name="n_cmd" valueReference="114" causality="output" variability="continuous" initial="calculated" description="Thrust command in effect over the last step (input or surge autopilot, clamped, after actuator.delay)">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 25 -->
    <ScalarVariable name="delta_r_cmd" valueReference="115" causality="output" variability="continuous" initial="calculated" description="Rudder command in effect over the last step (input, or course autopilot plus delta_r_residual; clamped, after actuator.delay)">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- 26 -->
    <ScalarVariable name="delta_s_cmd" valueReference="116" causality="output" variability="continuous" initial="calculated" description="Elevator command in effect over the last step (input, or elevation autopilot plus delta_s_residual; clamped, after actuator.delay)">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- 27 -->
    <ScalarVariable name="current_total_north" valueReference="117" causality="output" variability="continuous" initial="calculated" description="Current acting on the vehicle, north (input plus built-in model)">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 28 -->
    <ScalarVariable name="current_total_east" valueReference="118" causality="output" variability="continuous" initial="calculated" description="Current acting on the vehicle, east (input plus built-in model)">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 29 -->
    <ScalarVariable name="current_total_down" valueReference="119" causality="output" variability="continuous" initial="calculated" description="Current acting on the vehicle, down (input plus built-in model)">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 30 -->
    <ScalarVariable name="s" valueReference="120" causality="output" variability="continuous" initial="calculated" description="Arc length of the closest point on the path; the truth (the sensors' report is measured.*)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 31 -->
    <ScalarVariable name="e" valueReference="121" causality="output" variability="continuous" initial="calculated" description="Cross-track error (Serret-Frenet frame of the active segment); the truth (the sensors' report is measured.*)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 32 -->
    <ScalarVariable name="h" valueReference="122" causality="output" variability="continuous" initial="calculated" description="Vertical-track error (Serret-Frenet frame of the active segment); the truth (the sensors' report is measured.*)">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 33 -->
    <ScalarVariable name="chi" valueReference="123" causality="output" variability="continuous" initial="calculated" description="Course angle of the vehicle over ground; the truth (the sensors' report is measured.*)">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- 34 -->
    <ScalarVariable name="upsilon" valueReference="124" causality="output" variability="continuous" initial="calculated" description="Elevation (flight-path) angle of the vehicle over ground, positive up; the truth (the sensors' report is measured.*)">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- 35 -->
    <ScalarVariable name="chi_d" valueReference="125" causality="output" variability="continuous" initial="calculated" description="Desired course: the line-of-sight course from the measured position (measured.*), bent by the avoidance rule while avoidance.enabled, or the input chi_d_cmd while setpoint.course_external (chi_los is the path's alone)">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- 36 -->
    <ScalarVariable name="upsilon_d" valueReference="126" causality="output" variability="continuous" initial="calculated" description="Desired elevation: the line-of-sight elevation from the measured position (measured.*), bent by the avoidance rule while avoidance.enabled, or the input upsilon_d_cmd while setpoint.elevation_external (upsilon_los is the path's alone)">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- 37 -->
    <ScalarVariable name="segment" valueReference="127" causality="output" variability="discrete" initial="calculated" description="Index of the active path segment, from 1 (of the true position: with sensor noise the line-of-sight targets take their own from the measured one)">
      <Integer/>
    </ScalarVariable>
    <!-- 38 -->
    <ScalarVariable name="path_complete" valueReference="128" causality="output" variability="discrete" initial="calculated" description="End of the path reached by the true position; latches until reset">
      <Boolean/>
    </ScalarVariable>
    <!-- 39 -->
    <ScalarVariable name="obs_e2e[1]" valueReference="129" causality="output" variability="continuous" initial="calculated" description="End-to-end observation 1: phi/pi, clipped to [-1, 1]; from the measured state (measured.*)">
      <Real unit="1" min="-1" max="1"/>
    </ScalarVariable>
    <!-- 40 -->
    <ScalarVariable name="obs_e2e[2]" valueReference="130" causality="output" variability="continuous" initial="calculated" description="End-to-end observation 2: theta/pi, clipped to [-1, 1]; from the measured state (measured.*)">
      <Real unit="1" min="-1" max="1"/>
    </ScalarVariable>
    <!-- 41 -->
    <ScalarVariable name="obs_e2e[3]" valueReference="131" causality="output" variability="continuous" initial="calculated" description="End-to-end observation 3: psi/pi, clipped to [-1, 1]; from the measured state (measured.*)">
      <Real unit="1" min="-1" max="1"/>
    </ScalarVariable>
    <!-- 42 -->
    <ScalarVariable name="obs_e2e[4]" valueReference="132" causality="output" variability="continuous" initial="calculated" description="End-to-end observation 4: p/1.2, clipped to [-1, 1]; from the measured state (measured.*)">
      <Real unit="1" min="-1" max="1"/>
    </ScalarVariable>
    <!-- 43 -->
    <ScalarVariable name="obs_e2e[5]" valueReference="133" causality="output" variability="continuous" initial="calculated" description="End-to-end observation 5: q/0.4, clipped to [-1, 1]; from the measured state (measured.*)">
      <Real unit="1" min="-1" max="1"/>
    </ScalarVariable>
    <!-- 44 -->
    <ScalarVariable name="obs_e2e[6]" valueReference="134" causality="output" variability="continuous" initial="calculated" description="End-to-end observation 6: r/0.4, clipped to [-1, 1]; from the measured state (measured.*)">
      <Real unit="1" min="-1" max="1"/>
    </ScalarVariable>
    <!-- 45 -->
    <ScalarVariable name="obs_e2e[7]" valueReference="135" causality="output" variability="continuous" initial="calculated" description="End-to-end observation 7: surge error (u_d - u_r)/2, clipped to [-1, 1]; from the measured state (measured.*)">
      <Real unit="1" min="-1" max="1"/>
    </ScalarVariable>
    <!-- 46 -->
    <ScalarVariable name="obs_e2e[8]" valueReference="136" causality="output" variability="continuous" initial="calculated" description="End-to-end observation 8: course error chi~/pi, clipped to [-1, 1]; from the measured state (measured.*)">
      <Real unit="1" min="-1" max="1"/>
    </ScalarVariable>
    <!-- 47 -->
    <ScalarVariable name="obs_e2e[9]" valueReference="137" causality="output" variability="continuous" initial="calculated" description="End-to-end observation 9: elevation error upsilon~/pi, clipped to [-1, 1]; from the measured state (measured.*)">
      <Real unit="1" min="-1" max="1"/>
    </ScalarVariable>
    <!-- 48 -->
    <ScalarVariable name="obs_e2e[10]" valueReference="138" causality="output" variability="continuous" initial="calculated" description="End-to-end observation 10: cross-track error e/25, clipped to [-1, 1]; from the measured state (measured.*)">
      <Real unit="1" min="-1" max="1"/>
    </ScalarVariable>
    <!-- 49 -->
    <ScalarVariable name="obs_e2e[11]" valueReference="139" causality="output" variability="continuous" initial="calculated" description="End-to-end observation 11: vertical-track error h/25, clipped to [-1, 1]; from the measured state (measured.*)">
      <Real unit="1" min="-1" max="1"/>
    </ScalarVariable>
    <!-- 50 -->
    <ScalarVariable name="obs_ct[1]" valueReference="140" causality="output" variability="continuous" initial="calculated" description="Cross-track agent observation 1: u_r/2, clipped to [-1, 1]; from the measured state (measured.*)">
      <Real unit="1" min="-1" max="1"/>
    </ScalarVariable>
    <!-- 51 -->
    <ScalarVariable name="obs_ct[2]" valueReference="141" causality="output" variability="continuous" initial="calculated" description="Cross-track agent observation 2: v_r/0.3, clipped to [-1, 1]; from the measured state (measured.*)">
      <Real unit="1" min="-1" max="1"/>
    </ScalarVariable>
    <!-- 52 -->
    <ScalarVariable name="obs_ct[3]" valueReference="142" causality="output" variability="continuous" initial="calculated" description="Cross-track agent observation 3: w_r/0.3, clipped to [-1, 1]; from the measured state (measured.*)">
      <Real unit="1" min="-1" max="1"/>
    </ScalarVariable>
    <!-- 53 -->
    <ScalarVariable name="obs_ct[4]" valueReference="143" causality="output" variability="continuous" initial="calculated" description="Cross-track agent observation 4: phi/pi, clipped to [-1, 1]; from the measured state (measured.*)">
      <Real unit="1" min="-1" max="1"/>
    </ScalarVariable>
    <!-- 54 -->
    <ScalarVariable name="obs_ct[5]" valueReference="144" causality="output" variability="continuous" initial="calculated" description="Cross-track agent observation 5: theta/pi, clipped to [-1, 1]; from the measured state (measured.*)">
      <Real unit="1" min="-1" max="1"/>
    </ScalarVariable>
    <!-- 55 -->
    <ScalarVariable name="obs_ct[6]" valueReference="145" causality="output" variability="continuous" initial="calculated" description="Cross-track agent observation 6: psi/pi, clipped to [-1, 1]; from the measured state (measured.*)">
      <Real unit="1" min="-1" max="1"/>
    </ScalarVariable>
    <!-- 56 -->
    <ScalarVariable name="obs_ct[7]" valueReference="146" causality="output" variability="continuous" initial="calculated" description="Cross-track agent observation 7: p/1.2, clipped to [-1, 1]; from the measured state (measured.*)">
      <Real unit="1" min="-1" max="1"/>
    </ScalarVariable>
    <!-- 57 -->
    <ScalarVariable name="obs_ct[8]" valueReference="147" causality="output" variability="continuous" initial="calculated" description="Cross-track agent observation 8: q/0.4, clipped to [-1, 1]; from the measured state (measured.*)">
      <Real unit="1" min="-1" max="1"/>
    </ScalarVariable>
    <!-- 58 -->
    <ScalarVariable name="obs_ct[9]" valueReference="148" causality="output" variability="continuous" initial="calculated" description="Cross-track agent observation 9: r/0.4, clipped to [-1, 1]; from the measured state (measured.*)">
      <Real unit="1" min="-1" max="1"/>
    </ScalarVariable>
    <!-- 59 -->
    <ScalarVariable name="obs_ct[10]" valueReference="149" causality="output" variability="continuous" initial="calculated" description="Cross-track agent observation 10: surge error (u_d - u_r)/2, clipped to [-1, 1]; from the measured state (measured.*)">
      <Real unit="1" min="-1" max="1"/>
    </ScalarVariable>
    <!-- 60 -->
    <ScalarVariable name="obs_ct[11]" valueReference="150" causality="output" variability="continuous" initial="calculated" description="Cross-track agent observation 11: course error chi~/pi, clipped to [-1, 1]; from the measured state (measured.*)">
      <Real unit="1" min="-1" max="1"/>
    </ScalarVariable>
    <!-- 61 -->
    <ScalarVariable name="obs_ct[12]" valueReference="151" causality="output" variability="continuous" initial="calculated" description="Cross-track agent observation 12: elevation error upsilon~/pi, clipped to [-1, 1]; from the measured state (measured.*)">
      <Real unit="1" min="-1" max="1"/>
    </ScalarVariable>
    <!-- 62 -->
    <ScalarVariable name="obs_ct[13]" valueReference="152" causality="output" variability="continuous" initial="calculated" description="Cross-track agent observation 13: cross-track error e/25, clipped to [-1, 1]; from the measured state (measured.*)">
      <Real unit="1" min="-1" max="1"/>
    </ScalarVariable>
    <!-- 63 -->
    <ScalarVariable name="obs_ct[14]" valueReference="153" causality="output" variability="continuous" initial="calculated" description="Cross-track agent observation 14: vertical-track error h/25, clipped to [-1, 1]; from the measured state (measured.*)">
      <Real unit="1" min="-1" max="1"/>
    </ScalarVariable>
    <!-- 64 -->
    <ScalarVariable name="obs_ct[15]" valueReference="154" causality="output" variability="continuous" initial="calculated" description="Cross-track agent observation 15: thrust command n applied over the last step, clipped to [-1, 1]; from the measured state (measured.*)">
      <Real unit="1" min="-1" max="1"/>
    </ScalarVariable>
    <!-- 65 -->
    <ScalarVariable name="obs_ct[16]" valueReference="155" causality="output" variability="continuous" initial="calculated" description="Cross-track agent observation 16: actual elevator angle / (pi/6), clipped to [-1, 1]; from the measured state (measured.*)">
      <Real unit="1" min="-1" max="1"/>
    </ScalarVariable>
    <!-- 66 -->
    <ScalarVariable name="obs_vt[1]" valueReference="156" causality="output" variability="continuous" initial="calculated" description="Vertical-track agent observation 1: u_r/2, clipped to [-1, 1]; from the measured state (measured.*)">
      <Real unit="1" min="-1" max="1"/>
    </ScalarVariable>
    <!-- 67 -->
    <ScalarVariable name="obs_vt[2]" valueReference="157" causality="output" variability="continuous" initial="calculated" description="Vertical-track agent observation 2: v_r/0.3, clipped to [-1, 1]; from the measured state (measured.*)">
      <Real unit="1" min="-1" max="1"/>
    </ScalarVariable>
    <!-- 68 -->
    <ScalarVariable name="obs_vt[3]" valueReference="158" causality="output" variability="continuous" initial="calculated" description="Vertical-track agent observation 3: w_r/0.3, clipped to [-1, 1]; from the measured state (measured.*)">
      <Real unit="1" min="-1" max="1"/>
    </ScalarVariable>
    <!-- 69 -->
    <ScalarVariable name="obs_vt[4]" valueReference="159" causality="output" variability="continuous" initial="calculated" description="Vertical-track agent observation 4: phi/pi, clipped to [-1, 1]; from the measured state (measured.*)">
      <Real unit="1" min="-1" max="1"/>
    </ScalarVariable>
    <!-- 70 -->
    <ScalarVariable name="obs_vt[5]" valueReference="160" causality="output" variability="continuous" initial="calculated" description="Vertical-track agent observation 5: theta/pi, clipped to [-1, 1]; from the measured state (measured.*)">
      <Real unit="1" min="-1" max="1"/>
    </ScalarVariable>
    <!-- 71 -->
    <ScalarVariable name="obs_vt[6]" valueReference="161" causality="output" variability="continuous" initial="calculated" description="Vertical-track agent observation 6: psi/pi, clipped to [-1, 1]; from the measured state (measured.*)">
      <Real unit="1" min="-1" max="1"/>
    </ScalarVariable>
    <!-- 72 -->
    <ScalarVariable name="obs_vt[7]" valueReference="162" causality="output" variability="continuous" initial="calculated" description="Vertical-track agent observation 7: p/1.2, clipped to [-1, 1]; from the measured state (measured.*)">
      <Real unit="1" min="-1" max="1"/>
    </ScalarVariable>
    <!-- 73 -->
    <ScalarVariable name="obs_vt[8]" valueReference="163" causality="output" variability="continuous" initial="calculated" description="Vertical-track agent observation 8: q/0.4, clipped to [-1, 1]; from the measured state (measured.*)">
      <Real unit="1" min="-1" max="1"/>
    </ScalarVariable>
    <!-- 74 -->
    <ScalarVariable name="obs_vt[9]" valueReference="164" causality="output" variability="continuous" initial="calculated" description="Vertical-track agent observation 9: r/0.4, clipped to [-1, 1]; from the measured state (measured.*)">
      <Real unit="1" min="-1" max="1"/>
    </ScalarVariable>
    <!-- 75 -->
    <ScalarVariable name="obs_vt[10]" valueReference="165" causality="output" variability="continuous" initial="calculated" description="Vertical-track agent observation 10: surge error (u_d - u_r)/2, clipped to [-1, 1]; from the measured state (measured.*)">
      <Real unit="1" min="-1" max="1"/>
    </ScalarVariable>
    <!-- 76 -->
    <ScalarVariable name="obs_vt[11]" valueReference="166" causality="output" variability="continuous" initial="calculated" description="Vertical-track agent observation 11: course error chi~/pi, clipped to [-1, 1]; from the measured state (measured.*)">
      <Real unit="1" min="-1" max="1"/>
    </ScalarVariable>
    <!-- 77 -->
    <ScalarVariable name="obs_vt[12]" valueReference="167" causality="output" variability="continuous" initial="calculated" description="Vertical-track agent observation 12: elevation error upsilon~/pi, clipped to [-1, 1]; from the measured state (measured.*)">
      <Real unit="1" min="-1" max="1"/>
    </ScalarVariable>
    <!-- 78 -->
    <ScalarVariable name="obs_vt[13]" valueReference="168" causality="output" variability="continuous" initial="calculated" description="Vertical-track agent observation 13: cross-track error e/25, clipped to [-1, 1]; from the measured state (measured.*)">
      <Real unit="1" min="-1" max="1"/>
    </ScalarVariable>
    <!-- 79 -->
    <ScalarVariable name="obs_vt[14]" valueReference="169" causality="output" variability="continuous" initial="calculated" description="Vertical-track agent observation 14: vertical-track error h/25, clipped to [-1, 1]; from the measured state (measured.*)">
      <Real unit="1" min="-1" max="1"/>
    </ScalarVariable>
    <!-- 80 -->
    <ScalarVariable name="obs_vt[15]" valueReference="170" causality="output" variability="continuous" initial="calculated" description="Vertical-track agent observation 15: thrust command n applied over the last step, clipped to [-1, 1]; from the measured state (measured.*)">
      <Real unit="1" min="-1" max="1"/>
    </ScalarVariable>
    <!-- 81 -->
    <ScalarVariable name="obs_vt[16]" valueReference="171" causality="output" variability="continuous" initial="calculated" description="Vertical-track agent observation 16: actual rudder angle / (pi/6), clipped to [-1, 1]; from the measured state (measured.*)">
      <Real unit="1" min="-1" max="1"/>
    </ScalarVariable>
    <!-- 82 -->
    <ScalarVariable name="integrator" valueReference="1000" causality="parameter" variability="fixed" description="Fixed-step integrator of the equations of motion: rk4 is the classical 4th-order Runge-Kutta (fins integrated with the state, current at every stage; default, internal step 0.01 s), euler the explicit Euler with the discrete fin filter (the authors' reference step). Items: 1=rk4; 2=euler">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
    <!-- 83 -->
    <ScalarVariable name="internal_step" valueReference="1001" causality="parameter" variability="fixed" description="Internal integration step; a communication step that is not a multiple ends with an exact partial step">
      <Real unit="s" min="1e-6" max="0.1" start="0.01"/>
    </ScalarVariable>
    <!-- 84 -->
    <ScalarVariable name="waypoints" valueReference="1002" causality="parameter" variability="fixed" description="Waypoints 'x,y,z; x,y,z; ...' in m (NED), at least 2, no zero-length segment; empty: a random path from path_seed and n_waypoints">
      <String start="0,0,0; 50,15,5; 80,5,-5; 120,10,0; 150,0,0"/>
    </ScalarVariable>
    <!-- 85 -->
    <ScalarVariable name="path_seed" valueReference="1003" causality="parameter" variability="fixed" description="Seed of the random path generator (used when waypoints is empty)">
      <Integer start="0"/>
    </ScalarVariable>
    <!-- 86 -->
    <ScalarVariable name="n_waypoints" valueReference="1004" causality="parameter" variability="fixed" description="Number of waypoints of a random path, the origin included">
      <Integer min="2" max="1000" start="12"/>
    </ScalarVariable>
    <!-- 87 -->
    <ScalarVariable name="path" valueReference="1005" causality="calculatedParameter" variability="fixed" initial="calculated" description="The waypoints in use (given or generated), same grammar as waypoints, full precision">
      <String/>
    </ScalarVariable>
    <!-- 88 -->
    <ScalarVariable name="path_length" valueReference="1006" causality="calculatedParameter" variability="fixed" initial="calculated" description="Length of the path in use">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 89 -->
    <ScalarVariable name="start.x" valueReference="1007" causality="parameter" variability="fixed" description="Initial x">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 90 -->
    <ScalarVariable name="start.y" valueReference="1008" causality="parameter" variability="fixed" description="Initial y">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 91 -->
    <ScalarVariable name="start.z" valueReference="1009" causality="parameter" variability="fixed" description="Initial z">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- 92 -->
    <ScalarVariable name="start.phi" valueReference="1010" causality="parameter" variability="fixed" description="Initial phi">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <!-- 93 -->
    <ScalarVariable name="start.theta" valueReference="1011" causality="parameter" variability="fixed" description="Initial theta (replaced by the first segment's elevation/azimuth while start.align_to_path)">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <!-- 94 -->
    <ScalarVariable name="start.psi" valueReference="1012" causality="parameter" variability="fixed" description="Initial psi (replaced by the first segment's elevation/azimuth while start.align_to_path)">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <!-- 95 -->
    <ScalarVariable name="start.u_r" valueReference="1013" causality="parameter" variability="fixed" description="Initial u_r">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- 96 -->
    <ScalarVariable name="start.v_r" valueReference="1014" causality="parameter" variability="fixed" description="Initial v_r">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- 97 -->
    <ScalarVariable name="start.w_r" valueReference="1015" causality="parameter" variability="fixed" description="Initial w_r">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- 98 -->
    <ScalarVariable name="start.p" valueReference="1016" causality="parameter" variability="fixed" description="Initial p">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <!-- 99 -->
    <ScalarVariable name="start.q" valueReference="1017" causality="parameter" variability="fixed" description="Initial q">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <!-- 100 -->
    <ScalarVariable name="start.r" valueReference="1018" causality="parameter" variability="fixed" description="Initial r">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <!-- 101 -->
    <ScalarVariable name="start.align_to_path" valueReference="1019" causality="parameter" variability="fixed" description="Start with theta and psi aligned to the first path segment instead of start.theta and start.psi">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- 102 -->
    <ScalarVariable name="fin_time_constant" valueReference="1020" causality="parameter" variability="fixed" description="Time constant of the first-order fin lag; 0: no lag">
      <Real unit="s" min="0" start="0.2"/>
    </ScalarVariable>
    <!-- 103 -->
    <ScalarVariable name="current.model" valueReference="1021" causality="parameter" variability="fixed" description="Built-in ocean current model, added to the current inputs: input_only (none, the inputs only), gauss_markov (random-walk intensity from V_min, V_max, mu, fixed direction alpha, beta), constant (intensity V0 in the direction alpha, beta). Items: 1=input_only; 2=gauss_markov; 3=constant">
      <Integer min="1" max="3" start="1"/>
    </ScalarVariable>
    <!-- 104 -->
    <ScalarVariable name="current.seed" valueReference="1022" causality="parameter" variability="fixed" description="Seed of the built-in current model's random numbers">
      <Integer start="0"/>
    </ScalarVariable>
    <!-- 105 -->
    <ScalarVariable name="current.V_min" valueReference="1023" causality="parameter" variability="fixed" description="Gauss-Markov lower intensity bound">
      <Real unit="m/s" start="0.5"/>
    </ScalarVariable>
    <!-- 106 -->
    <ScalarVariable name="current.V_max" valueReference="1024" causality="parameter" variability="fixed" description="Gauss-Markov upper intensity bound">
      <Real unit="m/s" start="1.0"/>
    </ScalarVariable>
    <!-- 107 -->
    <ScalarVariable name="current.mu" valueReference="1025" causality="parameter" variability="fixed" description="Gauss-Markov decay rate">
      <Real unit="1/s" start="0.2"/>
    </ScalarVariable>
    <!-- 108 -->
    <ScalarVariable name="current.V0" valueReference="1026" causality="parameter" variability="fixed" description="Initial current intensity">
      <Real unit="m/s" start="0.75"/>
    </ScalarVariable>
    <!-- 109 -->
    <ScalarVariable name="current.alpha" valueReference="1027" causality="parameter" variability="fixed" description="Current direction: v_c = V [cos(alpha)cos(beta), sin(beta), sin(alpha)cos(beta)] (NED)">
      <Real unit="rad" displayUnit="deg" start="0.7853981633974483"/>
    </ScalarVariable>
    <!-- 110 -->
    <ScalarVariable name="current.beta" valueReference="1028" causality="parameter" variability="fixed" description="Current direction, second angle (see current.alpha)">
      <Real unit="rad" displayUnit="deg" start="0.5235987755982988"/>
    </ScalarVariable>
    <!-- 111 -->
    <ScalarVariable name="current.randomize" valueReference="1029" causality="parameter" variability="fixed" description="Draw V0 ~ U(0.5, 1), alpha ~ U(-pi, pi), beta ~ U(-pi/4, pi/4) from current.seed instead of the given values">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 112 -->
    <ScalarVariable name="lookahead" valueReference="1030" causality="parameter" variability="tunable" description="Line-of-sight look-ahead distance Delta">
      <Real unit="m" min="1e-3" start="3"/>
    </ScalarVariable>
    <!-- 113 -->
    <ScalarVariable name="u_d" valueReference="1031" causality="parameter" variability="tunable" description="Desired (cruise) surge speed, unless setpoint.surge_external (then the input u_d_cmd)">
      <Real unit="m/s" start="1.5"/>
    </ScalarVariable>
    <!-- 114 -->
    <ScalarVariable name="autopilot.surge" valueReference="1032" causality="parameter" variability="tunable" description="The PI surge-speed autopilot drives the thrust (input n ignored)">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- 115 -->
    <ScalarVariable name="autopilot.rudder" valueReference="1033" causality="parameter" variability="tunable" description="The PID course autopilot drives the rudder (input delta_r ignored)">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- 116 -->
    <ScalarVariable name="autopilot.elevator" valueReference="1034" causality="parameter" variability="tunable" description="The PID elevation autopilot drives the elevator (input delta_s ignored)">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- 117 -->
    <ScalarVariable name="setpoint.surge_external" valueReference="1044" causality="parameter" variability="tunable" description="The surge PI follows the input u_d_cmd instead of the parameter u_d">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 118 -->
    <ScalarVariable name="setpoint.course_external" valueReference="1045" causality="parameter" variability="tunable" description="The rudder PID follows the input chi_d_cmd instead of the line-of-sight course (chi_d outputs the input)">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 119 -->
    <ScalarVariable name="setpoint.elevation_external" valueReference="1046" causality="parameter" variability="tunable" description="The elevator PID follows the input upsilon_d_cmd instead of the line-of-sight elevation (upsilon_d outputs the input)">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 120 -->
    <ScalarVariable name="autopilot.surge_kp" valueReference="1035" causality="parameter" variability="tunable" description="Proportional gain: multiplies the speed error (u_d - u_r)/2 in m/s; the surge PI sums the terms into the thrust command n, clamped">
      <Real unit="s/m" start="2"/>
    </ScalarVariable>
    <!-- 121 -->
    <ScalarVariable name="autopilot.surge_ki" valueReference="1036" causality="parameter" variability="tunable" description="Integral gain: multiplies the time integral of the speed error (u_d - u_r)/2 in m/s; the surge PI sums the terms into the thrust command n, clamped">
      <Real unit="1/m" start="1.5"/>
    </ScalarVariable>
    <!-- 122 -->
    <ScalarVariable name="autopilot.rudder_kp" valueReference="1037" causality="parameter" variability="tunable" description="Proportional gain: multiplies the course error ssa(chi_d - chi)/pi in rad; the course PID sums the terms into minus the rudder command / (pi/6), clamped">
      <Real unit="1/rad" start="1.8"/>
    </ScalarVariable>
    <!-- 123 -->
    <ScalarVariable name="autopilot.rudder_ki" valueReference="1038" causality="parameter" variability="tunable" description="Integral gain: multiplies the time integral of the course error ssa(chi_d - chi)/pi in rad; the course PID sums the terms into minus the rudder command / (pi/6), clamped">
      <Real unit="1/(rad.s)" start="0.01"/>
    </ScalarVariable>
    <!-- 124 -->
    <ScalarVariable name="autopilot.rudder_kd" valueReference="1039" causality="parameter" variability="tunable" description="Derivative gain: multiplies the rate of change of the course error ssa(chi_d - chi)/pi in rad; the course PID sums the terms into minus the rudder command / (pi/6), clamped">
      <Real unit="s/rad" start="0.035"/>
    </ScalarVariable>
    <!-- 125 -->
    <ScalarVariable name="autopilot.elevator_kp" valueReference="1040" causality="parameter" variability="tunable" description="Proportional gain: multiplies the elevation error ssa(upsilon_d - upsilon)/pi in rad; the elevation PID sums the terms into minus the elevator command / (pi/6), clamped">
      <Real unit="1/rad" start="3.5"/>
    </ScalarVariable>
    <!-- 126 -->
    <ScalarVariable name="autopilot.elevator_ki" valueReference="1041" causality="parameter" variability="tunable" description="Integral gain: multiplies the time integral of the elevation error ssa(upsilon_d - upsilon)/pi in rad; the elevation PID sums the terms into minus the elevator command / (pi/6), clamped">
      <Real unit="1/(rad.s)" start="0.05"/>
    </ScalarVariable>
    <!-- 127 -->
    <ScalarVariable name="autopilot.elevator_kd" valueReference="1042" causality="parameter" variability="tunable" description="Derivative gain: multiplies the rate of change of the elevation error ssa(upsilon_d - upsilon)/pi in rad; the elevation PID sums the terms into minus the elevator command / (pi/6), clamped">
      <Real unit="s/rad" start="0.03"/>
    </ScalarVariable>
    <!-- 128 -->
    <ScalarVariable name="stop_at_path_end" valueReference="1043" causality="parameter" variability="fixed" description="Stop the simulation at the internal step where the path completes: that fmi2DoStep returns fmi2Discard and the FMU reports terminated">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 129 -->
    <ScalarVariable name="delta_r_residual" valueReference="10" causality="input" variability="continuous" description="Added to the rudder autopilot's command before the clamp, while autopilot.rudder drives the rudder (a residual policy's correction); ignored, with a warning logged once, while the rudder follows delta_r">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <!-- 130 -->
    <ScalarVariable name="delta_s_residual" valueReference="11" causality="input" variability="continuous" description="Added to the elevator autopilot's command before the clamp, while autopilot.elevator drives the elevator; ignored, with a warning logged once, while the elevator follows delta_s">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <!-- 131 -->
    <ScalarVariable name="delta_r_autopilot" valueReference="172" causality="output" variability="continuous" initial="calculated" description="The rudder autopilot's own command before the residual (what a residual policy corrects; held while autopilot.rudder is off); delta_r_cmd is the command in effect">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- 132 -->
    <ScalarVariable name="delta_s_autopilot" valueReference="173" causality="output" variability="continuous" initial="calculated" description="The elevator autopilot's own command before the residual (held while autopilot.elevator is off); delta_s_cmd is the command in effect">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- 133 -->
    <ScalarVariable name="thrust" valueReference="174" causality="output" variability="continuous" initial="calculated" description="The thrust in effect after the thrust lag, as a fraction of vehicle.thrust_max (n_cmd without actuator.thrust_time_constant)">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 134 -->
    <ScalarVariable name="measured.x" valueReference="180" causality="output" variability="continuous" initial="calculated" description="x as the sensors report it: the truth plus the position group's noise and bias (sensor.*), equal to x without them; what the autopilots, the line-of-sight targets and the observations see">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 135 -->
    <ScalarVariable name="measured.y" valueReference="181" causality="output" variability="continuous" initial="calculated" description="y as the sensors report it: the truth plus the position group's noise and bias (sensor.*), equal to y without them; what the autopilots, the line-of-sight targets and the observations see">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 136 -->
    <ScalarVariable name="measured.z" valueReference="182" causality="output" variability="continuous" initial="calculated" description="z as the sensors report it: the truth plus the position group's noise and bias (sensor.*), equal to z without them; what the autopilots, the line-of-sight targets and the observations see">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 137 -->
    <ScalarVariable name="measured.phi" valueReference="183" causality="output" variability="continuous" initial="calculated" description="phi as the sensors report it: the truth plus the attitude group's noise and bias (sensor.*), equal to phi without them; what the autopilots, the line-of-sight targets and the observations see">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- 138 -->
    <ScalarVariable name="measured.theta" valueReference="184" causality="output" variability="continuous" initial="calculated" description="theta as the sensors report it: the truth plus the attitude group's noise and bias (sensor.*), equal to theta without them; what the autopilots, the line-of-sight targets and the observations see">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- 139 -->
    <ScalarVariable name="measured.psi" valueReference="185" causality="output" variability="continuous" initial="calculated" description="psi as the sensors report it: the truth plus the attitude group's noise and bias (sensor.*), equal to psi without them; what the autopilots, the line-of-sight targets and the observations see">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- 140 -->
    <ScalarVariable name="measured.u_r" valueReference="186" causality="output" variability="continuous" initial="calculated" description="u_r as the sensors report it: the truth plus the velocity group's noise and bias (sensor.*), equal to u_r without them; what the autopilots, the line-of-sight targets and the observations see">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 141 -->
    <ScalarVariable name="measured.v_r" valueReference="187" causality="output" variability="continuous" initial="calculated" description="v_r as the sensors report it: the truth plus the velocity group's noise and bias (sensor.*), equal to v_r without them; what the autopilots, the line-of-sight targets and the observations see">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 142 -->
    <ScalarVariable name="measured.w_r" valueReference="188" causality="output" variability="continuous" initial="calculated" description="w_r as the sensors report it: the truth plus the velocity group's noise and bias (sensor.*), equal to w_r without them; what the autopilots, the line-of-sight targets and the observations see">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- 143 -->
    <ScalarVariable name="measured.p" valueReference="189" causality="output" variability="continuous" initial="calculated" description="p as the sensors report it: the truth plus the rate group's noise and bias (sensor.*), equal to p without them; what the autopilots, the line-of-sight targets and the observations see">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- 144 -->
    <ScalarVariable name="measured.q" valueReference="190" causality="output" variability="continuous" initial="calculated" description="q as the sensors report it: the truth plus the rate group's noise and bias (sensor.*), equal to q without them; what the autopilots, the line-of-sight targets and the observations see">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- 145 -->
    <ScalarVariable name="measured.r" valueReference="191" causality="output" variability="continuous" initial="calculated" description="r as the sensors report it: the truth plus the rate group's noise and bias (sensor.*), equal to r without them; what the autopilots, the line-of-sight targets and the observations see">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- 146 -->
    <ScalarVariable name="vehicle.m" valueReference="1100" causality="parameter" variability="fixed" description="Mass (the paper's LAUV: 18.0); strictly positive (checked at fmi2ExitInitializationMode)">
      <Real unit="kg" min="0" start="18.0"/>
    </ScalarVariable>
    <!-- 147 -->
    <ScalarVariable name="vehicle.g" valueReference="1101" causality="parameter" variability="fixed" description="Gravity (the paper's LAUV: 9.81); strictly positive (checked at fmi2ExitInitializationMode)">
      <Real unit="m/s2" min="0" start="9.81"/>
    </ScalarVariable>
    <!-- 148 -->
    <ScalarVariable name="vehicle.net_buoyancy" valueReference="1102" causality="parameter" variability="fixed" description="Buoyancy minus weight (slightly buoyant: 1 N) (the paper's LAUV: 1.0)">
      <Real unit="N" start="1.0"/>
    </ScalarVariable>
    <!-- 149 -->
    <ScalarVariable name="vehicle.length" valueReference="1103" causality="parameter" variability="fixed" description="Length (the paper's LAUV: 1.08); strictly positive (checked at fmi2ExitInitializationMode)">
      <Real unit="m" min="0" start="1.08"/>
    </ScalarVariable>
    <!-- 150 -->
    <ScalarVariable name="vehicle.diameter" valueReference="1104" causality="parameter" variability="fixed" description="Diameter (the paper's LAUV: 0.15); strictly positive (checked at fmi2ExitInitializationMode)">
      <Real unit="m" min="0" start="0.15"/>
    </ScalarVariable>
    <!-- 151 -->
    <ScalarVariable name="vehicle.z_g" valueReference="1105" causality="parameter" variability="fixed" description="Centre of gravity below the centre of buoyancy (at the CO) (the paper's LAUV: 0.01)">
      <Real unit="m" start="0.01"/>
    </ScalarVariable>
    <!-- 152 -->
    <ScalarVariable name="vehicle.inertia_scale" valueReference="1106" causality="parameter" variability="fixed" description="Factor on the spheroid's moments of inertia (1: the paper's, from mass and size) (the paper's LAUV: 1.0); strictly positive (checked at fmi2ExitInitializationMode)">
      <Real unit="1" min="0" start="1.0"/>
    </ScalarVariable>
    <!-- 153 -->
    <ScalarVariable name="vehicle.added_mass_scale" valueReference="1107" causality="parameter" variability="fixed" description="Factor on the spheroid's added mass (1: the paper's, from mass and size) (the paper's LAUV: 1.0); strictly positive (checked at fmi2ExitInitializationMode)">
      <Real unit="1" min="0" start="1.0"/>
    </ScalarVariable>
    <!-- 154 -->
    <ScalarVariable name="vehicle.x_u" valueReference="1108" causality="parameter" variability="fixed" description="Linear surge damping X_u (the paper's LAUV: -2.4); zero or negative (dissipative)">
      <Real unit="kg/s" max="0" start="-2.4"/>
    </ScalarVariable>
    <!-- 155 -->
    <ScalarVariable name="vehicle.y_v" valueReference="1109" causality="parameter" variability="fixed" description="Linear sway damping Y_v (the paper's LAUV: -23.0); zero or negative (dissipative)">
      <Real unit="kg/s" max="0" start="-23.0"/>
    </ScalarVariable>
    <!-- 156 -->
    <ScalarVariable name="vehicle.y_r" valueReference="1110" causality="parameter" variability="fixed" description="Linear sway damping from yaw rate Y_r (the paper's LAUV: 11.5)">
      <Real unit="kg.m/s" start="11.5"/>
    </ScalarVariable>
    <!-- 157 -->
    <ScalarVariable name="vehicle.z_w" valueReference="1111" causality="parameter" variability="fixed" description="Linear heave damping Z_w (the paper's LAUV: -23.0); zero or negative (dissipative)">
      <Real unit="kg/s" max="0" start="-23.0"/>
    </ScalarVariable>
    <!-- 158 -->
    <ScalarVariable name="vehicle.z_q" valueReference="1112" causality="parameter" variability="fixed" description="Linear heave damping from pitch rate Z_q (the paper's LAUV: -11.5)">
      <Real unit="kg.m/s" start="-11.5"/>
    </ScalarVariable>
    <!-- 159 -->
    <ScalarVariable name="vehicle.k_p" valueReference="1113" causality="parameter" variability="fixed" description="Linear roll damping K_p (the paper's LAUV: -0.3); zero or negative (dissipative)">
      <Real unit="kg.m2/s" max="0" start="-0.3"/>
    </ScalarVariable>
    <!-- 160 -->
    <ScalarVariable name="vehicle.m_w" valueReference="1114" causality="parameter" variability="fixed" description="Linear pitch damping from heave M_w (the paper's LAUV: 3.1)">
      <Real unit="kg.m/s" start="3.1"/>
    </ScalarVariable>
    <!-- 161 -->
    <ScalarVariable name="vehicle.m_q" valueReference="1115" causality="parameter" variability="fixed" description="Linear pitch damping M_q (the paper's LAUV: -9.7); zero or negative (dissipative)">
      <Real unit="kg.m2/s" max="0" start="-9.7"/>
    </ScalarVariable>
    <!-- 162 -->
    <ScalarVariable name="vehicle.n_v" valueReference="1116" causality="parameter" variability="fixed" description="Linear yaw damping from sway N_v (the paper's LAUV: -3.1)">
      <Real unit="kg.m/s" start="-3.1"/>
    </ScalarVariable>
    <!-- 163 -->
    <ScalarVariable name="vehicle.n_r" valueReference="1117" causality="parameter" variability="fixed" description="Linear yaw damping N_r (the paper's LAUV: -9.7); zero or negative (dissipative)">
      <Real unit="kg.m2/s" max="0" start="-9.7"/>
    </ScalarVariable>
    <!-- 164 -->
    <ScalarVariable name="vehicle.x_uu" valueReference="1118" causality="parameter" variability="fixed" description="Quadratic surge damping X_u|u| (the paper's LAUV: -2.4); zero or negative (dissipative)">
      <Real unit="kg/m" max="0" start="-2.4"/>
    </ScalarVariable>
    <!-- 165 -->
    <ScalarVariable name="vehicle.y_vv" valueReference="1119" causality="parameter" variability="fixed" description="Quadratic sway damping Y_v|v| (the paper's LAUV: -80.0); zero or negative (dissipative)">
      <Real unit="kg/m" max="0" start="-80.0"/>
    </ScalarVariable>
    <!-- 166 -->
    <ScalarVariable name="vehicle.y_rr" valueReference="1120" causality="parameter" variability="fixed" description="Quadratic sway damping from yaw rate Y_r|r| (the paper's LAUV: 0.3)">
      <Real unit="kg.m" start="0.3"/>
    </ScalarVariable>
    <!-- 167 -->
    <ScalarVariable name="vehicle.z_ww" valueReference="1121" causality="parameter" variability="fixed" description="Quadratic heave damping Z_w|w| (the paper's LAUV: -80.0); zero or negative (dissipative)">
      <Real unit="kg/m" max="0" start="-80.0"/>
    </ScalarVariable>
    <!-- 168 -->
    <ScalarVariable name="vehicle.z_qq" valueReference="1122" causality="parameter" variability="fixed" description="Quadratic heave damping from pitch rate Z_q|q| (the paper's LAUV: -0.3)">
      <Real unit="kg.m" start="-0.3"/>
    </ScalarVariable>
    <!-- 169 -->
    <ScalarVariable name="vehicle.k_pp" valueReference="1123" causality="parameter" variability="fixed" description="Quadratic roll damping K_p|p| (the paper's LAUV: -0.0006); zero or negative (dissipative)">
      <Real unit="kg.m2" max="0" start="-0.0006"/>
    </ScalarVariable>
    <!-- 170 -->
    <ScalarVariable name="vehicle.m_ww" valueReference="1124" causality="parameter" variability="fixed" description="Quadratic pitch damping from heave M_w|w| (the paper's LAUV: 1.5)">
      <Real unit="kg" start="1.5"/>
    </ScalarVariable>
    <!-- 171 -->
    <ScalarVariable name="vehicle.m_qq" valueReference="1125" causality="parameter" variability="fixed" description="Quadratic pitch damping M_q|q| (the paper's LAUV: -9.1); zero or negative (dissipative)">
      <Real unit="kg.m2" max="0" start="-9.1"/>
    </ScalarVariable>
    <!-- 172 -->
    <ScalarVariable name="vehicle.n_vv" valueReference="1126" causality="parameter" variability="fixed" description="Quadratic yaw damping from sway N_v|v| (the paper's LAUV: -1.5)">
      <Real unit="kg" start="-1.5"/>
    </ScalarVariable>
    <!-- 173 -->
    <ScalarVariable name="vehicle.n_rr" valueReference="1127" causality="parameter" variability="fixed" description="Quadratic yaw damping N_r|r| (the paper's LAUV: -9.1); zero or negative (dissipative)">
      <Real unit="kg.m2" max="0" start="-9.1"/>
    </ScalarVariable>
    <!-- 174 -->
    <ScalarVariable name="vehicle.rho" valueReference="1128" causality="parameter" variability="fixed" description="Water density (the paper's LAUV: 1000.0); strictly positive (checked at fmi2ExitInitializationMode)">
      <Real unit="kg/m3" min="0" start="1000.0"/>
    </ScalarVariable>
    <!-- 175 -->
    <ScalarVariable name="vehicle.c_lb" valueReference="1129" causality="parameter" variability="fixed" description="Body lift coefficient (the paper's LAUV: 1.24)">
      <Real unit="1" start="1.24"/>
    </ScalarVariable>
    <!-- 176 -->
    <ScalarVariable name="vehicle.c_lf" valueReference="1130" causality="parameter" variability="fixed" description="Fin lift coefficient (the paper's LAUV: 3.0)">
      <Real unit="1" start="3.0"/>
    </ScalarVariable>
    <!-- 177 -->
    <ScalarVariable name="vehicle.s_fin" valueReference="1131" causality="parameter" variability="fixed" description="Fin area (the paper's LAUV: 0.0064); strictly positive (checked at fmi2ExitInitializationMode)">
      <Real unit="m2" min="0" start="0.0064"/>
    </ScalarVariable>
    <!-- 178 -->
    <ScalarVariable name="vehicle.x_b" valueReference="1132" causality="parameter" variability="fixed" description="Body lift position (the paper's LAUV: -0.4)">
      <Real unit="m" start="-0.4"/>
    </ScalarVariable>
    <!-- 179 -->
    <ScalarVariable name="vehicle.x_fin" valueReference="1133" causality="parameter" variability="fixed" description="Fin lift position (the paper's LAUV: -0.4)">
      <Real unit="m" start="-0.4"/>
    </ScalarVariable>
    <!-- 180 -->
    <ScalarVariable name="vehicle.thrust_max" valueReference="1134" causality="parameter" variability="fixed" description="Thrust per unit command: T = thrust_max n, n in [0, 1] (the paper's LAUV: 14.0); strictly positive (checked at fmi2ExitInitializationMode)">
      <Real unit="N" min="0" start="14.0"/>
    </ScalarVariable>
    <!-- 181 -->
    <ScalarVariable name="vehicle.weight" valueReference="1200" causality="calculatedParameter" variability="fixed" description="Weight W = m g; derived from vehicle.*, computed once per initialization">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 182 -->
    <ScalarVariable name="vehicle.buoyancy" valueReference="1201" causality="calculatedParameter" variability="fixed" description="Buoyancy B = W + net_buoyancy; derived from vehicle.*, computed once per initialization">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- 183 -->
    <ScalarVariable name="vehicle.inertia[1]" valueReference="1202" causality="calculatedParameter" variability="fixed" description="Moments of inertia about the CG (I_x, I_y, I_z): a spheroid's of mass m, length and diameter, times inertia_scale; derived from vehicle.*, computed once per initialization">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <!-- 184 -->
    <ScalarVariable name="vehicle.inertia[2]" valueReference="1203" causality="calculatedParameter" variability="fixed" description="Moments of inertia about the CG (I_x, I_y, I_z): a spheroid's of mass m, length and diameter, times inertia_scale; derived from vehicle.*, computed once per initialization">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <!-- 185 -->
    <ScalarVariable name="vehicle.inertia[3]" valueReference="1204" causality="calculatedParameter" variability="fixed" description="Moments of inertia about the CG (I_x, I_y, I_z): a spheroid's of mass m, length and diameter, times inertia_scale; derived from vehicle.*, computed once per initialization">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <!-- 186 -->
    <ScalarVariable name="vehicle.added_mass[1]" valueReference="1205" causality="calculatedParameter" variability="fixed" description="Added mass (X_udot, Y_vdot, Z_wdot, K_pdot, M_qdot, N_rdot) of a prolate spheroid of the vehicle's mass and size, times added_mass_scale; kg for the first three, kg.m2 for the others; derived from vehicle.*, computed once per initialization">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- 187 -->
    <ScalarVariable name="vehicle.added_mass[2]" valueReference="1206" causality="calculatedParameter" variability="fixed" description="Added mass (X_udot, Y_vdot, Z_wdot, K_pdot, M_qdot, N_rdot) of a prolate spheroid of the vehicle's mass and size, times added_mass_scale; kg for the first three, kg.m2 for the others; derived from vehicle.*, computed once per initialization">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- 188 -->
    <ScalarVariable name="vehicle.added_mass[3]" valueReference="1207" causality="calculatedParameter" variability="fixed" description="Added mass (X_udot, Y_vdot, Z_wdot, K_pdot, M_qdot, N_rdot) of a prolate spheroid of the vehicle's mass and size, times added_mass_scale; kg for the first three, kg.m2 for the others; derived from vehicle.*, computed once per initialization">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- 189 -->
    <ScalarVariable name="vehicle.added_mass[4]" valueReference="1208" causality="calculatedParameter" variability="fixed" description="Added mass (X_udot, Y_vdot, Z_wdot, K_pdot, M_qdot, N_rdot) of a prolate spheroid of the vehicle's mass and size, times added_mass_scale; kg for the first three, kg.m2 for the others; derived from vehicle.*, computed once per initialization">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <!-- 190 -->
    <ScalarVariable name="vehicle.added_mass[5]" valueReference="1209" causality="calculatedParameter" variability="fixed" description="Added mass (X_udot, Y_vdot, Z_wdot, K_pdot, M_qdot, N_rdot) of a prolate spheroid of the vehicle's mass and size, times added_mass_scale; kg for the first three, kg.m2 for the others; derived from vehicle.*, computed once per initialization">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <!-- 191 -->
    <ScalarVariable name="vehicle.added_mass[6]" valueReference="1210" causality="calculatedParameter" variability="fixed" description="Added mass (X_udot, Y_vdot, Z_wdot, K_pdot, M_qdot, N_rdot) of a prolate spheroid of the vehicle's mass and size, times added_mass_scale; kg for the first three, kg.m2 for the others; derived from vehicle.*, computed once per initialization">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <!-- 192 -->
    <ScalarVariable name="vehicle.body_lift[1]" valueReference="1211" causality="calculatedParameter" variability="fixed" description="Body lift (Y_uvb, Z_uwb, M_uwb, N_uvb) from rho, diameter, length, c_lb and x_b; derived from vehicle.*, computed once per initialization">
      <Real unit="kg/m"/>
    </ScalarVariable>
    <!-- 193 -->
    <ScalarVariable name="vehicle.body_lift[2]" valueReference="1212" causality="calculatedParameter" variability="fixed" description="Body lift (Y_uvb, Z_uwb, M_uwb, N_uvb) from rho, diameter, length, c_lb and x_b; derived from vehicle.*, computed once per initialization">
      <Real unit="kg/m"/>
    </ScalarVariable>
    <!-- 194 -->
    <ScalarVariable name="vehicle.body_lift[3]" valueReference="1213" causality="calculatedParameter" variability="fixed" description="Body lift (Y_uvb, Z_uwb, M_uwb, N_uvb) from rho, diameter, length, c_lb and x_b; derived from vehicle.*, computed once per initialization">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- 195 -->
    <ScalarVariable name="vehicle.body_lift[4]" valueReference="1214" causality="calculatedParameter" variability="fixed" description="Body lift (Y_uvb, Z_uwb, M_uwb, N_uvb) from rho, diameter, length, c_lb and x_b; derived from vehicle.*, computed once per initialization">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- 196 -->
    <ScalarVariable name="vehicle.fin_lift[1]" valueReference="1215" causality="calculatedParameter" variability="fixed" description="Fin lift (Y_uvf, Z_uwf, N_uvf, M_uwf, Y_urf, Z_uqf, N_urf, M_uqf) from rho, c_lf, s_fin and x_fin; derived from vehicle.*, computed once per initialization">
      <Real unit="kg/m"/>
    </ScalarVariable>
    <!-- 197 -->
    <ScalarVariable name="vehicle.fin_lift[2]" valueReference="1216" causality="calculatedParameter" variability="fixed" description="Fin lift (Y_uvf, Z_uwf, N_uvf, M_uwf, Y_urf, Z_uqf, N_urf, M_uqf) from rho, c_lf, s_fin and x_fin; derived from vehicle.*, computed once per initialization">
      <Real unit="kg/m"/>
    </ScalarVariable>
    <!-- 198 -->
    <ScalarVariable name="vehicle.fin_lift[3]" valueReference="1217" causality="calculatedParameter" variability="fixed" description="Fin lift (Y_uvf, Z_uwf, N_uvf, M_uwf, Y_urf, Z_uqf, N_urf, M_uqf) from rho, c_lf, s_fin and x_fin; derived from vehicle.*, computed once per initialization">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- 199 -->
    <ScalarVariable name="vehicle.fin_lift[4]" valueReference="1218" causality="calculatedParameter" variability="fixed" description="Fin lift (Y_uvf, Z_uwf, N_uvf, M_uwf, Y_urf, Z_uqf, N_urf, M_uqf) from rho, c_lf, s_fin and x_fin; derived from vehicle.*, computed once per initialization">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- 200 -->
    <ScalarVariable name="vehicle.fin_lift[5]" valueReference="1219" causality="calculatedParameter" variability="fixed" description="Fin lift (Y_uvf, Z_uwf, N_uvf, M_uwf, Y_urf, Z_uqf, N_urf, M_uqf) from rho, c_lf, s_fin and x_fin; derived from vehicle.*, computed once per initialization">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- 201 -->
    <ScalarVariable name="vehicle.fin_lift[6]" valueReference="1220" causality="calculatedParameter" variability="fixed" description="Fin lift (Y_uvf, Z_uwf, N_uvf, M_uwf, Y_urf, Z_uqf, N_urf, M_uqf) from rho, c_lf, s_fin and x_fin; derived from vehicle.*, computed once per initialization">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- 202 -->
    <ScalarVariable name="vehicle.fin_lift[7]" valueReference="1221" causality="calculatedParameter" variability="fixed" description="Fin lift (Y_uvf, Z_uwf, N_uvf, M_uwf, Y_urf, Z_uqf, N_urf, M_uqf) from rho, c_lf, s_fin and x_fin; derived from vehicle.*, computed once per initialization">
      <Real unit="kg.m"/>
    </ScalarVariable>
    <!-- 203 -->
    <ScalarVariable name="vehicle.fin_lift[8]" valueReference="1222" causality="calculatedParameter" variability="fixed" description="Fin lift (Y_uvf, Z_uwf, N_uvf, M_uwf, Y_urf, Z_uqf, N_urf, M_uqf) from rho, c_lf, s_fin and x_fin; derived from vehicle.*, computed once per initialization">
      <Real unit="kg.m"/>
    </ScalarVariable>
    <!-- 204 -->
    <ScalarVariable name="vehicle.fin_control[1]" valueReference="1223" causality="calculatedParameter" variability="fixed" description="Fin control coefficients (Y_uudr, N_uudr, Z_uuds, M_uuds) from rho, c_lf, s_fin and x_fin; derived from vehicle.*, computed once per initialization">
      <Real unit="kg/m"/>
    </ScalarVariable>
    <!-- 205 -->
    <ScalarVariable name="vehicle.fin_control[2]" valueReference="1224" causality="calculatedParameter" variability="fixed" description="Fin control coefficients (Y_uudr, N_uudr, Z_uuds, M_uuds) from rho, c_lf, s_fin and x_fin; derived from vehicle.*, computed once per initialization">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- 206 -->
    <ScalarVariable name="vehicle.fin_control[3]" valueReference="1225" causality="calculatedParameter" variability="fixed" description="Fin control coefficients (Y_uudr, N_uudr, Z_uuds, M_uuds) from rho, c_lf, s_fin and x_fin; derived from vehicle.*, computed once per initialization">
      <Real unit="kg/m"/>
    </ScalarVariable>
    <!-- 207 -->
    <ScalarVariable name="vehicle.fin_control[4]" valueReference="1226" causality="calculatedParameter" variability="fixed" description="Fin control coefficients (Y_uudr, N_uudr, Z_uuds, M_uuds) from rho, c_lf, s_fin and x_fin; derived from vehicle.*, computed once per initialization">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- 208 -->
    <ScalarVariable name="sensor.noise.position" valueReference="1300" causality="parameter" variability="fixed" description="Standard deviation of the white Gaussian noise on each position measurement, drawn once per 0.1 s tick; 0: exact">
      <Real unit="m" min="0" start="0.0"/>
    </ScalarVariable>
    <!-- 209 -->
    <ScalarVariable name="sensor.noise.attitude" valueReference="1301" causality="parameter" variability="fixed" description="Standard deviation of the white Gaussian noise on each attitude measurement, drawn once per 0.1 s tick; 0: exact">
      <Real unit="rad" min="0" start="0.0" displayUnit="deg"/>
    </ScalarVariable>
    <!-- 210 -->
    <ScalarVariable name="sensor.noise.velocity" valueReference="1302" causality="parameter" variability="fixed" description="Standard deviation of the white Gaussian noise on each velocity measurement, drawn once per 0.1 s tick; 0: exact">
      <Real unit="m/s" min="0" start="0.0"/>
    </ScalarVariable>
    <!-- 211 -->
    <ScalarVariable name="sensor.noise.rate" valueReference="1303" causality="parameter" variability="fixed" description="Standard deviation of the white Gaussian noise on each rate measurement, drawn once per 0.1 s tick; 0: exact">
      <Real unit="rad/s" min="0" start="0.0" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- 212 -->
    <ScalarVariable name="sensor.bias.position" valueReference="1304" causality="parameter" variability="fixed" description="Intensity of the random-walk bias on each position measurement (its standard deviation grows as this times the square root of the time); 0: none">
      <Real unit="m/sqrt(s)" min="0" start="0.0"/>
    </ScalarVariable>
    <!-- 213 -->
    <ScalarVariable name="sensor.bias.attitude" valueReference="1305" causality="parameter" variability="fixed" description="Intensity of the random-walk bias on each attitude measurement (its standard deviation grows as this times the square root of the time); 0: none">
      <Real unit="rad/sqrt(s)" min="0" start="0.0"/>
    </ScalarVariable>
    <!-- 214 -->
    <ScalarVariable name="sensor.bias.velocity" valueReference="1306" causality="parameter" variability="fixed" description="Intensity of the random-walk bias on each velocity measurement (its standard deviation grows as this times the square root of the time); 0: none">
      <Real unit="m/s/sqrt(s)" min="0" start="0.0"/>
    </ScalarVariable>
    <!-- 215 -->
    <ScalarVariable name="sensor.bias.rate" valueReference="1307" causality="parameter" variability="fixed" description="Intensity of the random-walk bias on each rate measurement (its standard deviation grows as this times the square root of the time); 0: none">
      <Real unit="rad/s/sqrt(s)" min="0" start="0.0"/>
    </ScalarVariable>
    <!-- 216 -->
    <ScalarVariable name="sensor.seed" valueReference="1308" causality="parameter" variability="fixed" description="Seed of the sensors' noise and bias stream (Xoshiro256++, normals by rand_distr); its state is part of the saved FMU state">
      <Integer start="0"/>
    </ScalarVariable>
    <!-- 217 -->
    <ScalarVariable name="actuator.thrust_time_constant" valueReference="1320" causality="parameter" variability="fixed" description="Time constant of a first-order lag of the thrust; 0: the thrust follows the command at once">
      <Real unit="s" min="0" start="0.0"/>
    </ScalarVariable>
    <!-- 218 -->
    <ScalarVariable name="actuator.fin_rate_limit" valueReference="1321" causality="parameter" variability="fixed" description="Largest rate of either fin angle; 0: no limit">
      <Real unit="rad/s" displayUnit="deg/s" min="0" start="0.0"/>
    </ScalarVariable>
    <!-- 219 -->
    <ScalarVariable name="actuator.delay" valueReference="1322" causality="parameter" variability="fixed" description="Transport delay of every actuator command, from the autopilots and the inputs alike, in 0.1 s controller ticks (at most 20); with a delay, commands reach the actuators at the ticks only">
      <Integer min="0" max="20" start="0"/>
    </ScalarVariable>
    <!-- 220 -->
    <ScalarVariable name="path_generator" valueReference="1400" causality="parameter" variability="fixed" description="Generator of the random path, used when waypoints is empty (n_waypoints counts for both): paper draws segments of 50-99 m with azimuth and elevation changes N(0, (pi/12)^2) (the paper's training paths), colav 50 m segments with azimuth and elevation each U(-45, 45) degrees (the documentation's collision-avoidance section). Items: 1=paper; 2=colav">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
    <!-- 221 -->
    <ScalarVariable name="obstacles" valueReference="1401" causality="parameter" variability="fixed" description="Spheres 'x,y,z,r; x,y,z,r; ...' in m (NED), r &gt; 0, finite numbers, at most 256 with the drawn ones; empty: none. Malformed: refused at fmi2ExitInitializationMode with what is wrong and where">
      <String start=""/>
    </ScalarVariable>
    <!-- 222 -->
    <ScalarVariable name="obstacle.level" valueReference="1402" causality="parameter" variability="fixed" description="Spheres drawn on the path in use by the rules of the documentation's collision-avoidance section, clear of the given ones, added to them: intermediate 1 or 2 on the path, proficient 3 on the path, advanced 3 on it and 5 around it. Items: 0=none; 1=intermediate; 2=proficient; 3=advanced">
      <Integer min="0" max="3" start="0"/>
    </ScalarVariable>
    <!-- 223 -->
    <ScalarVariable name="obstacle.seed" valueReference="1403" causality="parameter" variability="fixed" description="Seed of the drawn spheres' stream (Xoshiro256++, its own stream: not the path's, the current's or the sensors')">
      <Integer start="0"/>
    </ScalarVariable>
    <!-- 224 -->
    <ScalarVariable name="obstacles_in_use" valueReference="1404" causality="calculatedParameter" variability="fixed" initial="calculated" description="Every sphere in use, the given ones then the drawn ones, same grammar as obstacles, full precision">
      <String/>
    </ScalarVariable>
    <!-- 225 -->
    <ScalarVariable name="sonar.range" valueReference="1405" causality="parameter" variability="fixed" description="Range of the forward-looking sonar's rays">
      <Real unit="m" min="1e-3" start="25.0"/>
    </ScalarVariable>
    <!-- 226 -->
    <ScalarVariable name="sonar.span_horizontal" valueReference="1406" causality="parameter" variability="fixed" description="Horizontal span of the sonar's fan of 15 x 15 rays (columns from port to starboard, evenly spaced, the middle one straight ahead)">
      <Real unit="rad" displayUnit="deg" min="1e-6" max="6.283185307179586" start="2.443460952792061"/>
    </ScalarVariable>
    <!-- 227 -->
    <ScalarVariable name="sonar.span_vertical" valueReference="1407" causality="parameter" variability="fixed" description="Vertical span of the sonar's fan (rows from the lowest ray up)">
      <Real unit="rad" displayUnit="deg" min="1e-6" max="6.283185307179586" start="2.443460952792061"/>
    </ScalarVariable>
    <!-- 228 -->
    <ScalarVariable name="sonar.period" valueReference="1408" causality="parameter" variability="fixed" description="Sonar update period in 0.1 s controller ticks: the readings are computed for the initial pose and then at the end of every period-th tick from the pose at that instant, and held in between">
      <Integer min="1" start="10"/>
    </ScalarVariable>
    <!-- 229 -->
    <ScalarVariable name="collision.safety_radius" valueReference="1409" causality="parameter" variability="fixed" description="Radius of the safety sphere around the vehicle's origin: a collision is this sphere touching an obstacle">
      <Real unit="m" min="0" start="1.0"/>
    </ScalarVariable>
    <!-- 230 -->
    <ScalarVariable name="avoidance.enabled" valueReference="1410" causality="parameter" variability="tunable" description="A classical reactive avoidance rule on the sonar (a gap-seeking rule after the vector field histogram, Borenstein and Koren 1991; stated in the documentation) bends the line-of-sight targets that the autopilots follow (chi_d, upsilon_d); chi_los and upsilon_los stay the path's. Off: the path's targets">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- 231 -->
    <ScalarVariable name="avoidance.distance" valueReference="1411" causality="parameter" variability="tunable" description="Avoidance rule: a ray whose return is nearer than this is blocked">
      <Real unit="m" min="0" start="10.386758695144339"/>
    </ScalarVariable>
    <!-- 232 -->
    <ScalarVariable name="avoidance.margin" valueReference="1412" causality="parameter" variability="tunable" description="Avoidance rule: a blocked ray also blocks the rays within this angle of it, horizontally and vertically">
      <Real unit="rad" displayUnit="deg" min="0" start="1.244091636204726"/>
    </ScalarVariable>
    <!-- 233 -->
    <ScalarVariable name="avoidance.gain" valueReference="1413" causality="parameter" variability="tunable" description="Avoidance rule: the fraction of the way from the path's target to the nearest free ray's direction that the bent target goes, when the path's direction is blocked">
      <Real unit="1" min="0" max="1" start="0.7008295573352156"/>
    </ScalarVariable>
    <!-- 234 -->
    <ScalarVariable name="sonar.closeness[1]" valueReference="400" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 1 from port, row 1 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 235 -->
    <ScalarVariable name="sonar.closeness[2]" valueReference="401" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 2 from port, row 1 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 236 -->
    <ScalarVariable name="sonar.closeness[3]" valueReference="402" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 3 from port, row 1 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 237 -->
    <ScalarVariable name="sonar.closeness[4]" valueReference="403" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 4 from port, row 1 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 238 -->
    <ScalarVariable name="sonar.closeness[5]" valueReference="404" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 5 from port, row 1 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 239 -->
    <ScalarVariable name="sonar.closeness[6]" valueReference="405" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 6 from port, row 1 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 240 -->
    <ScalarVariable name="sonar.closeness[7]" valueReference="406" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 7 from port, row 1 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 241 -->
    <ScalarVariable name="sonar.closeness[8]" valueReference="407" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 8 from port, row 1 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 242 -->
    <ScalarVariable name="sonar.closeness[9]" valueReference="408" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 9 from port, row 1 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 243 -->
    <ScalarVariable name="sonar.closeness[10]" valueReference="409" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 10 from port, row 1 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 244 -->
    <ScalarVariable name="sonar.closeness[11]" valueReference="410" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 11 from port, row 1 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 245 -->
    <ScalarVariable name="sonar.closeness[12]" valueReference="411" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 12 from port, row 1 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 246 -->
    <ScalarVariable name="sonar.closeness[13]" valueReference="412" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 13 from port, row 1 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 247 -->
    <ScalarVariable name="sonar.closeness[14]" valueReference="413" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 14 from port, row 1 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 248 -->
    <ScalarVariable name="sonar.closeness[15]" valueReference="414" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 15 from port, row 1 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 249 -->
    <ScalarVariable name="sonar.closeness[16]" valueReference="415" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 1 from port, row 2 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 250 -->
    <ScalarVariable name="sonar.closeness[17]" valueReference="416" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 2 from port, row 2 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 251 -->
    <ScalarVariable name="sonar.closeness[18]" valueReference="417" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 3 from port, row 2 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 252 -->
    <ScalarVariable name="sonar.closeness[19]" valueReference="418" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 4 from port, row 2 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 253 -->
    <ScalarVariable name="sonar.closeness[20]" valueReference="419" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 5 from port, row 2 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 254 -->
    <ScalarVariable name="sonar.closeness[21]" valueReference="420" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 6 from port, row 2 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 255 -->
    <ScalarVariable name="sonar.closeness[22]" valueReference="421" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 7 from port, row 2 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 256 -->
    <ScalarVariable name="sonar.closeness[23]" valueReference="422" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 8 from port, row 2 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 257 -->
    <ScalarVariable name="sonar.closeness[24]" valueReference="423" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 9 from port, row 2 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 258 -->
    <ScalarVariable name="sonar.closeness[25]" valueReference="424" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 10 from port, row 2 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 259 -->
    <ScalarVariable name="sonar.closeness[26]" valueReference="425" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 11 from port, row 2 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 260 -->
    <ScalarVariable name="sonar.closeness[27]" valueReference="426" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 12 from port, row 2 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 261 -->
    <ScalarVariable name="sonar.closeness[28]" valueReference="427" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 13 from port, row 2 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 262 -->
    <ScalarVariable name="sonar.closeness[29]" valueReference="428" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 14 from port, row 2 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 263 -->
    <ScalarVariable name="sonar.closeness[30]" valueReference="429" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 15 from port, row 2 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 264 -->
    <ScalarVariable name="sonar.closeness[31]" valueReference="430" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 1 from port, row 3 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 265 -->
    <ScalarVariable name="sonar.closeness[32]" valueReference="431" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 2 from port, row 3 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 266 -->
    <ScalarVariable name="sonar.closeness[33]" valueReference="432" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 3 from port, row 3 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 267 -->
    <ScalarVariable name="sonar.closeness[34]" valueReference="433" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 4 from port, row 3 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 268 -->
    <ScalarVariable name="sonar.closeness[35]" valueReference="434" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 5 from port, row 3 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 269 -->
    <ScalarVariable name="sonar.closeness[36]" valueReference="435" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 6 from port, row 3 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 270 -->
    <ScalarVariable name="sonar.closeness[37]" valueReference="436" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 7 from port, row 3 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 271 -->
    <ScalarVariable name="sonar.closeness[38]" valueReference="437" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 8 from port, row 3 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 272 -->
    <ScalarVariable name="sonar.closeness[39]" valueReference="438" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 9 from port, row 3 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 273 -->
    <ScalarVariable name="sonar.closeness[40]" valueReference="439" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 10 from port, row 3 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 274 -->
    <ScalarVariable name="sonar.closeness[41]" valueReference="440" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 11 from port, row 3 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 275 -->
    <ScalarVariable name="sonar.closeness[42]" valueReference="441" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 12 from port, row 3 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 276 -->
    <ScalarVariable name="sonar.closeness[43]" valueReference="442" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 13 from port, row 3 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 277 -->
    <ScalarVariable name="sonar.closeness[44]" valueReference="443" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 14 from port, row 3 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 278 -->
    <ScalarVariable name="sonar.closeness[45]" valueReference="444" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 15 from port, row 3 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 279 -->
    <ScalarVariable name="sonar.closeness[46]" valueReference="445" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 1 from port, row 4 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 280 -->
    <ScalarVariable name="sonar.closeness[47]" valueReference="446" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 2 from port, row 4 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 281 -->
    <ScalarVariable name="sonar.closeness[48]" valueReference="447" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 3 from port, row 4 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 282 -->
    <ScalarVariable name="sonar.closeness[49]" valueReference="448" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 4 from port, row 4 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 283 -->
    <ScalarVariable name="sonar.closeness[50]" valueReference="449" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 5 from port, row 4 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 284 -->
    <ScalarVariable name="sonar.closeness[51]" valueReference="450" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 6 from port, row 4 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 285 -->
    <ScalarVariable name="sonar.closeness[52]" valueReference="451" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 7 from port, row 4 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 286 -->
    <ScalarVariable name="sonar.closeness[53]" valueReference="452" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 8 from port, row 4 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 287 -->
    <ScalarVariable name="sonar.closeness[54]" valueReference="453" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 9 from port, row 4 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 288 -->
    <ScalarVariable name="sonar.closeness[55]" valueReference="454" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 10 from port, row 4 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 289 -->
    <ScalarVariable name="sonar.closeness[56]" valueReference="455" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 11 from port, row 4 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 290 -->
    <ScalarVariable name="sonar.closeness[57]" valueReference="456" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 12 from port, row 4 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 291 -->
    <ScalarVariable name="sonar.closeness[58]" valueReference="457" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 13 from port, row 4 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 292 -->
    <ScalarVariable name="sonar.closeness[59]" valueReference="458" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 14 from port, row 4 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 293 -->
    <ScalarVariable name="sonar.closeness[60]" valueReference="459" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 15 from port, row 4 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 294 -->
    <ScalarVariable name="sonar.closeness[61]" valueReference="460" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 1 from port, row 5 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 295 -->
    <ScalarVariable name="sonar.closeness[62]" valueReference="461" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 2 from port, row 5 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 296 -->
    <ScalarVariable name="sonar.closeness[63]" valueReference="462" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 3 from port, row 5 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 297 -->
    <ScalarVariable name="sonar.closeness[64]" valueReference="463" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 4 from port, row 5 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 298 -->
    <ScalarVariable name="sonar.closeness[65]" valueReference="464" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 5 from port, row 5 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 299 -->
    <ScalarVariable name="sonar.closeness[66]" valueReference="465" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 6 from port, row 5 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 300 -->
    <ScalarVariable name="sonar.closeness[67]" valueReference="466" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 7 from port, row 5 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 301 -->
    <ScalarVariable name="sonar.closeness[68]" valueReference="467" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 8 from port, row 5 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 302 -->
    <ScalarVariable name="sonar.closeness[69]" valueReference="468" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 9 from port, row 5 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 303 -->
    <ScalarVariable name="sonar.closeness[70]" valueReference="469" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 10 from port, row 5 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 304 -->
    <ScalarVariable name="sonar.closeness[71]" valueReference="470" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 11 from port, row 5 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 305 -->
    <ScalarVariable name="sonar.closeness[72]" valueReference="471" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 12 from port, row 5 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 306 -->
    <ScalarVariable name="sonar.closeness[73]" valueReference="472" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 13 from port, row 5 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 307 -->
    <ScalarVariable name="sonar.closeness[74]" valueReference="473" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 14 from port, row 5 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 308 -->
    <ScalarVariable name="sonar.closeness[75]" valueReference="474" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 15 from port, row 5 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 309 -->
    <ScalarVariable name="sonar.closeness[76]" valueReference="475" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 1 from port, row 6 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 310 -->
    <ScalarVariable name="sonar.closeness[77]" valueReference="476" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 2 from port, row 6 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 311 -->
    <ScalarVariable name="sonar.closeness[78]" valueReference="477" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 3 from port, row 6 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 312 -->
    <ScalarVariable name="sonar.closeness[79]" valueReference="478" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 4 from port, row 6 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 313 -->
    <ScalarVariable name="sonar.closeness[80]" valueReference="479" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 5 from port, row 6 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 314 -->
    <ScalarVariable name="sonar.closeness[81]" valueReference="480" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 6 from port, row 6 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 315 -->
    <ScalarVariable name="sonar.closeness[82]" valueReference="481" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 7 from port, row 6 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 316 -->
    <ScalarVariable name="sonar.closeness[83]" valueReference="482" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 8 from port, row 6 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 317 -->
    <ScalarVariable name="sonar.closeness[84]" valueReference="483" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 9 from port, row 6 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 318 -->
    <ScalarVariable name="sonar.closeness[85]" valueReference="484" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 10 from port, row 6 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 319 -->
    <ScalarVariable name="sonar.closeness[86]" valueReference="485" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 11 from port, row 6 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 320 -->
    <ScalarVariable name="sonar.closeness[87]" valueReference="486" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 12 from port, row 6 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 321 -->
    <ScalarVariable name="sonar.closeness[88]" valueReference="487" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 13 from port, row 6 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 322 -->
    <ScalarVariable name="sonar.closeness[89]" valueReference="488" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 14 from port, row 6 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 323 -->
    <ScalarVariable name="sonar.closeness[90]" valueReference="489" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 15 from port, row 6 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 324 -->
    <ScalarVariable name="sonar.closeness[91]" valueReference="490" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 1 from port, row 7 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 325 -->
    <ScalarVariable name="sonar.closeness[92]" valueReference="491" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 2 from port, row 7 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 326 -->
    <ScalarVariable name="sonar.closeness[93]" valueReference="492" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 3 from port, row 7 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 327 -->
    <ScalarVariable name="sonar.closeness[94]" valueReference="493" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 4 from port, row 7 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 328 -->
    <ScalarVariable name="sonar.closeness[95]" valueReference="494" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 5 from port, row 7 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 329 -->
    <ScalarVariable name="sonar.closeness[96]" valueReference="495" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 6 from port, row 7 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 330 -->
    <ScalarVariable name="sonar.closeness[97]" valueReference="496" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 7 from port, row 7 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 331 -->
    <ScalarVariable name="sonar.closeness[98]" valueReference="497" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 8 from port, row 7 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 332 -->
    <ScalarVariable name="sonar.closeness[99]" valueReference="498" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 9 from port, row 7 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 333 -->
    <ScalarVariable name="sonar.closeness[100]" valueReference="499" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 10 from port, row 7 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 334 -->
    <ScalarVariable name="sonar.closeness[101]" valueReference="500" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 11 from port, row 7 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 335 -->
    <ScalarVariable name="sonar.closeness[102]" valueReference="501" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 12 from port, row 7 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 336 -->
    <ScalarVariable name="sonar.closeness[103]" valueReference="502" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 13 from port, row 7 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 337 -->
    <ScalarVariable name="sonar.closeness[104]" valueReference="503" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 14 from port, row 7 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 338 -->
    <ScalarVariable name="sonar.closeness[105]" valueReference="504" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 15 from port, row 7 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 339 -->
    <ScalarVariable name="sonar.closeness[106]" valueReference="505" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 1 from port, row 8 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 340 -->
    <ScalarVariable name="sonar.closeness[107]" valueReference="506" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 2 from port, row 8 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 341 -->
    <ScalarVariable name="sonar.closeness[108]" valueReference="507" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 3 from port, row 8 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 342 -->
    <ScalarVariable name="sonar.closeness[109]" valueReference="508" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 4 from port, row 8 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 343 -->
    <ScalarVariable name="sonar.closeness[110]" valueReference="509" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 5 from port, row 8 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 344 -->
    <ScalarVariable name="sonar.closeness[111]" valueReference="510" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 6 from port, row 8 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 345 -->
    <ScalarVariable name="sonar.closeness[112]" valueReference="511" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 7 from port, row 8 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 346 -->
    <ScalarVariable name="sonar.closeness[113]" valueReference="512" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 8 from port, row 8 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 347 -->
    <ScalarVariable name="sonar.closeness[114]" valueReference="513" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 9 from port, row 8 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 348 -->
    <ScalarVariable name="sonar.closeness[115]" valueReference="514" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 10 from port, row 8 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 349 -->
    <ScalarVariable name="sonar.closeness[116]" valueReference="515" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 11 from port, row 8 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 350 -->
    <ScalarVariable name="sonar.closeness[117]" valueReference="516" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 12 from port, row 8 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 351 -->
    <ScalarVariable name="sonar.closeness[118]" valueReference="517" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 13 from port, row 8 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 352 -->
    <ScalarVariable name="sonar.closeness[119]" valueReference="518" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 14 from port, row 8 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 353 -->
    <ScalarVariable name="sonar.closeness[120]" valueReference="519" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 15 from port, row 8 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 354 -->
    <ScalarVariable name="sonar.closeness[121]" valueReference="520" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 1 from port, row 9 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 355 -->
    <ScalarVariable name="sonar.closeness[122]" valueReference="521" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 2 from port, row 9 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 356 -->
    <ScalarVariable name="sonar.closeness[123]" valueReference="522" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 3 from port, row 9 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 357 -->
    <ScalarVariable name="sonar.closeness[124]" valueReference="523" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 4 from port, row 9 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 358 -->
    <ScalarVariable name="sonar.closeness[125]" valueReference="524" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 5 from port, row 9 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 359 -->
    <ScalarVariable name="sonar.closeness[126]" valueReference="525" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 6 from port, row 9 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 360 -->
    <ScalarVariable name="sonar.closeness[127]" valueReference="526" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 7 from port, row 9 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 361 -->
    <ScalarVariable name="sonar.closeness[128]" valueReference="527" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 8 from port, row 9 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 362 -->
    <ScalarVariable name="sonar.closeness[129]" valueReference="528" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 9 from port, row 9 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 363 -->
    <ScalarVariable name="sonar.closeness[130]" valueReference="529" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 10 from port, row 9 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 364 -->
    <ScalarVariable name="sonar.closeness[131]" valueReference="530" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 11 from port, row 9 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 365 -->
    <ScalarVariable name="sonar.closeness[132]" valueReference="531" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 12 from port, row 9 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 366 -->
    <ScalarVariable name="sonar.closeness[133]" valueReference="532" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 13 from port, row 9 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 367 -->
    <ScalarVariable name="sonar.closeness[134]" valueReference="533" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 14 from port, row 9 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 368 -->
    <ScalarVariable name="sonar.closeness[135]" valueReference="534" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 15 from port, row 9 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 369 -->
    <ScalarVariable name="sonar.closeness[136]" valueReference="535" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 1 from port, row 10 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 370 -->
    <ScalarVariable name="sonar.closeness[137]" valueReference="536" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 2 from port, row 10 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 371 -->
    <ScalarVariable name="sonar.closeness[138]" valueReference="537" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 3 from port, row 10 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 372 -->
    <ScalarVariable name="sonar.closeness[139]" valueReference="538" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 4 from port, row 10 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 373 -->
    <ScalarVariable name="sonar.closeness[140]" valueReference="539" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 5 from port, row 10 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 374 -->
    <ScalarVariable name="sonar.closeness[141]" valueReference="540" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 6 from port, row 10 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 375 -->
    <ScalarVariable name="sonar.closeness[142]" valueReference="541" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 7 from port, row 10 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 376 -->
    <ScalarVariable name="sonar.closeness[143]" valueReference="542" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 8 from port, row 10 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 377 -->
    <ScalarVariable name="sonar.closeness[144]" valueReference="543" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 9 from port, row 10 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 378 -->
    <ScalarVariable name="sonar.closeness[145]" valueReference="544" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 10 from port, row 10 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 379 -->
    <ScalarVariable name="sonar.closeness[146]" valueReference="545" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 11 from port, row 10 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 380 -->
    <ScalarVariable name="sonar.closeness[147]" valueReference="546" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 12 from port, row 10 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 381 -->
    <ScalarVariable name="sonar.closeness[148]" valueReference="547" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 13 from port, row 10 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 382 -->
    <ScalarVariable name="sonar.closeness[149]" valueReference="548" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 14 from port, row 10 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 383 -->
    <ScalarVariable name="sonar.closeness[150]" valueReference="549" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 15 from port, row 10 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 384 -->
    <ScalarVariable name="sonar.closeness[151]" valueReference="550" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 1 from port, row 11 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 385 -->
    <ScalarVariable name="sonar.closeness[152]" valueReference="551" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 2 from port, row 11 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 386 -->
    <ScalarVariable name="sonar.closeness[153]" valueReference="552" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 3 from port, row 11 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 387 -->
    <ScalarVariable name="sonar.closeness[154]" valueReference="553" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 4 from port, row 11 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 388 -->
    <ScalarVariable name="sonar.closeness[155]" valueReference="554" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 5 from port, row 11 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 389 -->
    <ScalarVariable name="sonar.closeness[156]" valueReference="555" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 6 from port, row 11 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 390 -->
    <ScalarVariable name="sonar.closeness[157]" valueReference="556" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 7 from port, row 11 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 391 -->
    <ScalarVariable name="sonar.closeness[158]" valueReference="557" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 8 from port, row 11 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 392 -->
    <ScalarVariable name="sonar.closeness[159]" valueReference="558" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 9 from port, row 11 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 393 -->
    <ScalarVariable name="sonar.closeness[160]" valueReference="559" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 10 from port, row 11 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 394 -->
    <ScalarVariable name="sonar.closeness[161]" valueReference="560" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 11 from port, row 11 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 395 -->
    <ScalarVariable name="sonar.closeness[162]" valueReference="561" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 12 from port, row 11 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 396 -->
    <ScalarVariable name="sonar.closeness[163]" valueReference="562" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 13 from port, row 11 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 397 -->
    <ScalarVariable name="sonar.closeness[164]" valueReference="563" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 14 from port, row 11 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 398 -->
    <ScalarVariable name="sonar.closeness[165]" valueReference="564" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 15 from port, row 11 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 399 -->
    <ScalarVariable name="sonar.closeness[166]" valueReference="565" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 1 from port, row 12 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 400 -->
    <ScalarVariable name="sonar.closeness[167]" valueReference="566" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 2 from port, row 12 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 401 -->
    <ScalarVariable name="sonar.closeness[168]" valueReference="567" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 3 from port, row 12 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 402 -->
    <ScalarVariable name="sonar.closeness[169]" valueReference="568" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 4 from port, row 12 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 403 -->
    <ScalarVariable name="sonar.closeness[170]" valueReference="569" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 5 from port, row 12 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 404 -->
    <ScalarVariable name="sonar.closeness[171]" valueReference="570" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 6 from port, row 12 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 405 -->
    <ScalarVariable name="sonar.closeness[172]" valueReference="571" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 7 from port, row 12 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 406 -->
    <ScalarVariable name="sonar.closeness[173]" valueReference="572" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 8 from port, row 12 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 407 -->
    <ScalarVariable name="sonar.closeness[174]" valueReference="573" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 9 from port, row 12 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 408 -->
    <ScalarVariable name="sonar.closeness[175]" valueReference="574" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 10 from port, row 12 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 409 -->
    <ScalarVariable name="sonar.closeness[176]" valueReference="575" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 11 from port, row 12 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 410 -->
    <ScalarVariable name="sonar.closeness[177]" valueReference="576" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 12 from port, row 12 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 411 -->
    <ScalarVariable name="sonar.closeness[178]" valueReference="577" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 13 from port, row 12 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 412 -->
    <ScalarVariable name="sonar.closeness[179]" valueReference="578" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 14 from port, row 12 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 413 -->
    <ScalarVariable name="sonar.closeness[180]" valueReference="579" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 15 from port, row 12 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 414 -->
    <ScalarVariable name="sonar.closeness[181]" valueReference="580" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 1 from port, row 13 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 415 -->
    <ScalarVariable name="sonar.closeness[182]" valueReference="581" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 2 from port, row 13 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 416 -->
    <ScalarVariable name="sonar.closeness[183]" valueReference="582" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 3 from port, row 13 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 417 -->
    <ScalarVariable name="sonar.closeness[184]" valueReference="583" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 4 from port, row 13 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 418 -->
    <ScalarVariable name="sonar.closeness[185]" valueReference="584" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 5 from port, row 13 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 419 -->
    <ScalarVariable name="sonar.closeness[186]" valueReference="585" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 6 from port, row 13 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 420 -->
    <ScalarVariable name="sonar.closeness[187]" valueReference="586" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 7 from port, row 13 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 421 -->
    <ScalarVariable name="sonar.closeness[188]" valueReference="587" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 8 from port, row 13 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 422 -->
    <ScalarVariable name="sonar.closeness[189]" valueReference="588" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 9 from port, row 13 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 423 -->
    <ScalarVariable name="sonar.closeness[190]" valueReference="589" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 10 from port, row 13 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 424 -->
    <ScalarVariable name="sonar.closeness[191]" valueReference="590" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 11 from port, row 13 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 425 -->
    <ScalarVariable name="sonar.closeness[192]" valueReference="591" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 12 from port, row 13 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 426 -->
    <ScalarVariable name="sonar.closeness[193]" valueReference="592" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 13 from port, row 13 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 427 -->
    <ScalarVariable name="sonar.closeness[194]" valueReference="593" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 14 from port, row 13 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 428 -->
    <ScalarVariable name="sonar.closeness[195]" valueReference="594" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 15 from port, row 13 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 429 -->
    <ScalarVariable name="sonar.closeness[196]" valueReference="595" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 1 from port, row 14 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 430 -->
    <ScalarVariable name="sonar.closeness[197]" valueReference="596" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 2 from port, row 14 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 431 -->
    <ScalarVariable name="sonar.closeness[198]" valueReference="597" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 3 from port, row 14 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 432 -->
    <ScalarVariable name="sonar.closeness[199]" valueReference="598" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 4 from port, row 14 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 433 -->
    <ScalarVariable name="sonar.closeness[200]" valueReference="599" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 5 from port, row 14 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 434 -->
    <ScalarVariable name="sonar.closeness[201]" valueReference="600" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 6 from port, row 14 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 435 -->
    <ScalarVariable name="sonar.closeness[202]" valueReference="601" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 7 from port, row 14 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 436 -->
    <ScalarVariable name="sonar.closeness[203]" valueReference="602" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 8 from port, row 14 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 437 -->
    <ScalarVariable name="sonar.closeness[204]" valueReference="603" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 9 from port, row 14 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 438 -->
    <ScalarVariable name="sonar.closeness[205]" valueReference="604" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 10 from port, row 14 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 439 -->
    <ScalarVariable name="sonar.closeness[206]" valueReference="605" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 11 from port, row 14 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 440 -->
    <ScalarVariable name="sonar.closeness[207]" valueReference="606" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 12 from port, row 14 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 441 -->
    <ScalarVariable name="sonar.closeness[208]" valueReference="607" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 13 from port, row 14 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 442 -->
    <ScalarVariable name="sonar.closeness[209]" valueReference="608" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 14 from port, row 14 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 443 -->
    <ScalarVariable name="sonar.closeness[210]" valueReference="609" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 15 from port, row 14 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 444 -->
    <ScalarVariable name="sonar.closeness[211]" valueReference="610" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 1 from port, row 15 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 445 -->
    <ScalarVariable name="sonar.closeness[212]" valueReference="611" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 2 from port, row 15 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 446 -->
    <ScalarVariable name="sonar.closeness[213]" valueReference="612" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 3 from port, row 15 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 447 -->
    <ScalarVariable name="sonar.closeness[214]" valueReference="613" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 4 from port, row 15 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 448 -->
    <ScalarVariable name="sonar.closeness[215]" valueReference="614" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 5 from port, row 15 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 449 -->
    <ScalarVariable name="sonar.closeness[216]" valueReference="615" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 6 from port, row 15 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 450 -->
    <ScalarVariable name="sonar.closeness[217]" valueReference="616" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 7 from port, row 15 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 451 -->
    <ScalarVariable name="sonar.closeness[218]" valueReference="617" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 8 from port, row 15 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 452 -->
    <ScalarVariable name="sonar.closeness[219]" valueReference="618" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 9 from port, row 15 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 453 -->
    <ScalarVariable name="sonar.closeness[220]" valueReference="619" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 10 from port, row 15 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 454 -->
    <ScalarVariable name="sonar.closeness[221]" valueReference="620" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 11 from port, row 15 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 455 -->
    <ScalarVariable name="sonar.closeness[222]" valueReference="621" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 12 from port, row 15 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 456 -->
    <ScalarVariable name="sonar.closeness[223]" valueReference="622" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 13 from port, row 15 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 457 -->
    <ScalarVariable name="sonar.closeness[224]" valueReference="623" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 14 from port, row 15 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 458 -->
    <ScalarVariable name="sonar.closeness[225]" valueReference="624" causality="output" variability="discrete" initial="calculated" description="Sonar closeness of ray (column 15 from port, row 15 from the lowest): 1 - distance/sonar.range to the nearest obstacle surface along the ray, 0 when none is in range; held between sonar updates">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 459 -->
    <ScalarVariable name="obs_colav[1]" valueReference="700" causality="output" variability="continuous" initial="calculated" description="Collision-avoidance observation 1: u_r/2, clipped to [-1, 1]; from the measured state (measured.*), the current in the measured attitude's body frame">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 460 -->
    <ScalarVariable name="obs_colav[2]" valueReference="701" causality="output" variability="continuous" initial="calculated" description="Collision-avoidance observation 2: v_r/0.3, clipped to [-1, 1]; from the measured state (measured.*), the current in the measured attitude's body frame">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 461 -->
    <ScalarVariable name="obs_colav[3]" valueReference="702" causality="output" variability="continuous" initial="calculated" description="Collision-avoidance observation 3: w_r/0.3, clipped to [-1, 1]; from the measured state (measured.*), the current in the measured attitude's body frame">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 462 -->
    <ScalarVariable name="obs_colav[4]" valueReference="703" causality="output" variability="continuous" initial="calculated" description="Collision-avoidance observation 4: phi/pi, clipped to [-1, 1]; from the measured state (measured.*), the current in the measured attitude's body frame">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 463 -->
    <ScalarVariable name="obs_colav[5]" valueReference="704" causality="output" variability="continuous" initial="calculated" description="Collision-avoidance observation 5: theta/pi, clipped to [-1, 1]; from the measured state (measured.*), the current in the measured attitude's body frame">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 464 -->
    <ScalarVariable name="obs_colav[6]" valueReference="705" causality="output" variability="continuous" initial="calculated" description="Collision-avoidance observation 6: psi/pi, clipped to [-1, 1]; from the measured state (measured.*), the current in the measured attitude's body frame">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 465 -->
    <ScalarVariable name="obs_colav[7]" valueReference="706" causality="output" variability="continuous" initial="calculated" description="Collision-avoidance observation 7: p/1.2, clipped to [-1, 1]; from the measured state (measured.*), the current in the measured attitude's body frame">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 466 -->
    <ScalarVariable name="obs_colav[8]" valueReference="707" causality="output" variability="continuous" initial="calculated" description="Collision-avoidance observation 8: q/0.4, clipped to [-1, 1]; from the measured state (measured.*), the current in the measured attitude's body frame">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 467 -->
    <ScalarVariable name="obs_colav[9]" valueReference="708" causality="output" variability="continuous" initial="calculated" description="Collision-avoidance observation 9: r/0.4, clipped to [-1, 1]; from the measured state (measured.*), the current in the measured attitude's body frame">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 468 -->
    <ScalarVariable name="obs_colav[10]" valueReference="709" causality="output" variability="continuous" initial="calculated" description="Collision-avoidance observation 10: the total current's body-frame x component (m/s), clipped to [-1, 1]; from the measured state (measured.*), the current in the measured attitude's body frame">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 469 -->
    <ScalarVariable name="obs_colav[11]" valueReference="710" causality="output" variability="continuous" initial="calculated" description="Collision-avoidance observation 11: the total current's body-frame y component (m/s), clipped to [-1, 1]; from the measured state (measured.*), the current in the measured attitude's body frame">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 470 -->
    <ScalarVariable name="obs_colav[12]" valueReference="711" causality="output" variability="continuous" initial="calculated" description="Collision-avoidance observation 12: the total current's body-frame z component (m/s), clipped to [-1, 1]; from the measured state (measured.*), the current in the measured attitude's body frame">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 471 -->
    <ScalarVariable name="obs_colav[13]" valueReference="712" causality="output" variability="continuous" initial="calculated" description="Collision-avoidance observation 13: course error ssa(chi_los - chi)/pi, clipped to [-1, 1]; from the measured state (measured.*), the current in the measured attitude's body frame">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 472 -->
    <ScalarVariable name="obs_colav[14]" valueReference="713" causality="output" variability="continuous" initial="calculated" description="Collision-avoidance observation 14: elevation error ssa(upsilon_los - upsilon)/pi, clipped to [-1, 1]; from the measured state (measured.*), the current in the measured attitude's body frame">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 473 -->
    <ScalarVariable name="obs_colav[15]" valueReference="714" causality="output" variability="continuous" initial="calculated" description="Collision-avoidance observation 15: the sonar closeness max-pooled over block (1, 1), rows 1-2 from the lowest and columns 1-2 from port">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 474 -->
    <ScalarVariable name="obs_colav[16]" valueReference="715" causality="output" variability="continuous" initial="calculated" description="Collision-avoidance observation 16: the sonar closeness max-pooled over block (1, 2), rows 1-2 from the lowest and columns 3-4 from port">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 475 -->
    <ScalarVariable name="obs_colav[17]" valueReference="716" causality="output" variability="continuous" initial="calculated" description="Collision-avoidance observation 17: the sonar closeness max-pooled over block (1, 3), rows 1-2 from the lowest and columns 5-6 from port">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 476 -->
    <ScalarVariable name="obs_colav[18]" valueReference="717" causality="output" variability="continuous" initial="calculated" description="Collision-avoidance observation 18: the sonar closeness max-pooled over block (1, 4), rows 1-2 from the lowest and columns 7-8 from port">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 477 -->
    <ScalarVariable name="obs_colav[19]" valueReference="718" causality="output" variability="continuous" initial="calculated" description="Collision-avoidance observation 19: the sonar closeness max-pooled over block (1, 5), rows 1-2 from the lowest and columns 9-10 from port">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 478 -->
    <ScalarVariable name="obs_colav[20]" valueReference="719" causality="output" variability="continuous" initial="calculated" description="Collision-avoidance observation 20: the sonar closeness max-pooled over block (1, 6), rows 1-2 from the lowest and columns 11-12 from port">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 479 -->
    <ScalarVariable name="obs_colav[21]" valueReference="720" causality="output" variability="continuous" initial="calculated" description="Collision-avoidance observation 21: the sonar closeness max-pooled over block (1, 7), rows 1-2 from the lowest and columns 13-14 from port">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 480 -->
    <ScalarVariable name="obs_colav[22]" valueReference="721" causality="output" variability="continuous" initial="calculated" description="Collision-avoidance observation 22: the sonar closeness max-pooled over block (1, 8), rows 1-2 from the lowest and column 15 from port">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 481 -->
    <ScalarVariable name="obs_colav[23]" valueReference="722" causality="output" variability="continuous" initial="calculated" description="Collision-avoidance observation 23: the sonar closeness max-pooled over block (2, 1), rows 3-4 from the lowest and columns 1-2 from port">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 482 -->
    <ScalarVariable name="obs_colav[24]" valueReference="723" causality="output" variability="continuous" initial="calculated" description="Collision-avoidance observation 24: the sonar closeness max-pooled over block (2, 2), rows 3-4 from the lowest and columns 3-4 from port">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 483 -->
    <ScalarVariable name="obs_colav[25]" valueReference="724" causality="output" variability="continuous" initial="calculated" description="Collision-avoidance observation 25: the sonar closeness max-pooled over block (2, 3), rows 3-4 from the lowest and columns 5-6 from port">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 484 -->
    <ScalarVariable name="obs_colav[26]" valueReference="725" causality="output" variability="continuous" initial="calculated" description="Collision-avoidance observation 26: the sonar closeness max-pooled over block (2, 4), rows 3-4 from the lowest and columns 7-8 from port">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 485 -->
    <ScalarVariable name="obs_colav[27]" valueReference="726" causality="output" variability="continuous" initial="calculated" description="Collision-avoidance observation 27: the sonar closeness max-pooled over block (2, 5), rows 3-4 from the lowest and columns 9-10 from port">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 486 -->
    <ScalarVariable name="obs_colav[28]" valueReference="727" causality="output" variability="continuous" initial="calculated" description="Collision-avoidance observation 28: the sonar closeness max-pooled over block (2, 6), rows 3-4 from the lowest and columns 11-12 from port">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 487 -->
    <ScalarVariable name="obs_colav[29]" valueReference="728" causality="output" variability="continuous" initial="calculated" description="Collision-avoidance observation 29: the sonar closeness max-pooled over block (2, 7), rows 3-4 from the lowest and columns 13-14 from port">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 488 -->
    <ScalarVariable name="obs_colav[30]" valueReference="729" causality="output" variability="continuous" initial="calculated" description="Collision-avoidance observation 30: the sonar closeness max-pooled over block (2, 8), rows 3-4 from the lowest and column 15 from port">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 489 -->
    <ScalarVariable name="obs_colav[31]" valueReference="730" causality="output" variability="continuous" initial="calculated" description="Collision-avoidance observation 31: the sonar closeness max-pooled over block (3, 1), rows 5-6 from the lowest and columns 1-2 from port">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 490 -->
    <ScalarVariable name="obs_colav[32]" valueReference="731" causality="output" variability="continuous" initial="calculated" description="Collision-avoidance observation 32: the sonar closeness max-pooled over block (3, 2), rows 5-6 from the lowest and columns 3-4 from port">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 491 -->
    <ScalarVariable name="obs_colav[33]" valueReference="732" causality="output" variability="continuous" initial="calculated" description="Collision-avoidance observation 33: the sonar closeness max-pooled over block (3, 3), rows 5-6 from the lowest and columns 5-6 from port">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 492 -->
    <ScalarVariable name="obs_colav[34]" valueReference="733" causality="output" variability="continuous" initial="calculated" description="Collision-avoidance observation 34: the sonar closeness max-pooled over block (3, 4), rows 5-6 from the lowest and columns 7-8 from port">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 493 -->
    <ScalarVariable name="obs_colav[35]" valueReference="734" causality="output" variability="continuous" initial="calculated" description="Collision-avoidance observation 35: the sonar closeness max-pooled over block (3, 5), rows 5-6 from the lowest and columns 9-10 from port">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 494 -->
    <ScalarVariable name="obs_colav[36]" valueReference="735" causality="output" variability="continuous" initial="calculated" description="Collision-avoidance observation 36: the sonar closeness max-pooled over block (3, 6), rows 5-6 from the lowest and columns 11-12 from port">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 495 -->
    <ScalarVariable name="obs_colav[37]" valueReference="736" causality="output" variability="continuous" initial="calculated" description="Collision-avoidance observation 37: the sonar closeness max-pooled over block (3, 7), rows 5-6 from the lowest and columns 13-14 from port">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 496 -->
    <ScalarVariable name="obs_colav[38]" valueReference="737" causality="output" variability="continuous" initial="calculated" description="Collision-avoidance observation 38: the sonar closeness max-pooled over block (3, 8), rows 5-6 from the lowest and column 15 from port">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 497 -->
    <ScalarVariable name="obs_colav[39]" valueReference="738" causality="output" variability="continuous" initial="calculated" description="Collision-avoidance observation 39: the sonar closeness max-pooled over block (4, 1), rows 7-8 from the lowest and columns 1-2 from port">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 498 -->
    <ScalarVariable name="obs_colav[40]" valueReference="739" causality="output" variability="continuous" initial="calculated" description="Collision-avoidance observation 40: the sonar closeness max-pooled over block (4, 2), rows 7-8 from the lowest and columns 3-4 from port">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 499 -->
    <ScalarVariable name="obs_colav[41]" valueReference="740" causality="output" variability="continuous" initial="calculated" description="Collision-avoidance observation 41: the sonar closeness max-pooled over block (4, 3), rows 7-8 from the lowest and columns 5-6 from port">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 500 -->
    <ScalarVariable name="obs_colav[42]" valueReference="741" causality="output" variability="continuous" initial="calculated" description="Collision-avoidance observation 42: the sonar closeness max-pooled over block (4, 4), rows 7-8 from the lowest and columns 7-8 from port">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 501 -->
    <ScalarVariable name="obs_colav[43]" valueReference="742" causality="output" variability="continuous" initial="calculated" description="Collision-avoidance observation 43: the sonar closeness max-pooled over block (4, 5), rows 7-8 from the lowest and columns 9-10 from port">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 502 -->
    <ScalarVariable name="obs_colav[44]" valueReference="743" causality="output" variability="continuous" initial="calculated" description="Collision-avoidance observation 44: the sonar closeness max-pooled over block (4, 6), rows 7-8 from the lowest and columns 11-12 from port">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 503 -->
    <ScalarVariable name="obs_colav[45]" valueReference="744" causality="output" variability="continuous" initial="calculated" description="Collision-avoidance observation 45: the sonar closeness max-pooled over block (4, 7), rows 7-8 from the lowest and columns 13-14 from port">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 504 -->
    <ScalarVariable name="obs_colav[46]" valueReference="745" causality="output" variability="continuous" initial="calculated" description="Collision-avoidance observation 46: the sonar closeness max-pooled over block (4, 8), rows 7-8 from the lowest and column 15 from port">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 505 -->
    <ScalarVariable name="obs_colav[47]" valueReference="746" causality="output" variability="continuous" initial="calculated" description="Collision-avoidance observation 47: the sonar closeness max-pooled over block (5, 1), rows 9-10 from the lowest and columns 1-2 from port">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 506 -->
    <ScalarVariable name="obs_colav[48]" valueReference="747" causality="output" variability="continuous" initial="calculated" description="Collision-avoidance observation 48: the sonar closeness max-pooled over block (5, 2), rows 9-10 from the lowest and columns 3-4 from port">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 507 -->
    <ScalarVariable name="obs_colav[49]" valueReference="748" causality="output" variability="continuous" initial="calculated" description="Collision-avoidance observation 49: the sonar closeness max-pooled over block (5, 3), rows 9-10 from the lowest and columns 5-6 from port">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 508 -->
    <ScalarVariable name="obs_colav[50]" valueReference="749" causality="output" variability="continuous" initial="calculated" description="Collision-avoidance observation 50: the sonar closeness max-pooled over block (5, 4), rows 9-10 from the lowest and columns 7-8 from port">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 509 -->
    <ScalarVariable name="obs_colav[51]" valueReference="750" causality="output" variability="continuous" initial="calculated" description="Collision-avoidance observation 51: the sonar closeness max-pooled over block (5, 5), rows 9-10 from the lowest and columns 9-10 from port">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 510 -->
    <ScalarVariable name="obs_colav[52]" valueReference="751" causality="output" variability="continuous" initial="calculated" description="Collision-avoidance observation 52: the sonar closeness max-pooled over block (5, 6), rows 9-10 from the lowest and columns 11-12 from port">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 511 -->
    <ScalarVariable name="obs_colav[53]" valueReference="752" causality="output" variability="continuous" initial="calculated" description="Collision-avoidance observation 53: the sonar closeness max-pooled over block (5, 7), rows 9-10 from the lowest and columns 13-14 from port">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 512 -->
    <ScalarVariable name="obs_colav[54]" valueReference="753" causality="output" variability="continuous" initial="calculated" description="Collision-avoidance observation 54: the sonar closeness max-pooled over block (5, 8), rows 9-10 from the lowest and column 15 from port">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 513 -->
    <ScalarVariable name="obs_colav[55]" valueReference="754" causality="output" variability="continuous" initial="calculated" description="Collision-avoidance observation 55: the sonar closeness max-pooled over block (6, 1), rows 11-12 from the lowest and columns 1-2 from port">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 514 -->
    <ScalarVariable name="obs_colav[56]" valueReference="755" causality="output" variability="continuous" initial="calculated" description="Collision-avoidance observation 56: the sonar closeness max-pooled over block (6, 2), rows 11-12 from the lowest and columns 3-4 from port">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 515 -->
    <ScalarVariable name="obs_colav[57]" valueReference="756" causality="output" variability="continuous" initial="calculated" description="Collision-avoidance observation 57: the sonar closeness max-pooled over block (6, 3), rows 11-12 from the lowest and columns 5-6 from port">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 516 -->
    <ScalarVariable name="obs_colav[58]" valueReference="757" causality="output" variability="continuous" initial="calculated" description="Collision-avoidance observation 58: the sonar closeness max-pooled over block (6, 4), rows 11-12 from the lowest and columns 7-8 from port">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 517 -->
    <ScalarVariable name="obs_colav[59]" valueReference="758" causality="output" variability="continuous" initial="calculated" description="Collision-avoidance observation 59: the sonar closeness max-pooled over block (6, 5), rows 11-12 from the lowest and columns 9-10 from port">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 518 -->
    <ScalarVariable name="obs_colav[60]" valueReference="759" causality="output" variability="continuous" initial="calculated" description="Collision-avoidance observation 60: the sonar closeness max-pooled over block (6, 6), rows 11-12 from the lowest and columns 11-12 from port">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 519 -->
    <ScalarVariable name="obs_colav[61]" valueReference="760" causality="output" variability="continuous" initial="calculated" description="Collision-avoidance observation 61: the sonar closeness max-pooled over block (6, 7), rows 11-12 from the lowest and columns 13-14 from port">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 520 -->
    <ScalarVariable name="obs_colav[62]" valueReference="761" causality="output" variability="continuous" initial="calculated" description="Collision-avoidance observation 62: the sonar closeness max-pooled over block (6, 8), rows 11-12 from the lowest and column 15 from port">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 521 -->
    <ScalarVariable name="obs_colav[63]" valueReference="762" causality="output" variability="continuous" initial="calculated" description="Collision-avoidance observation 63: the sonar closeness max-pooled over block (7, 1), rows 13-14 from the lowest and columns 1-2 from port">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 522 -->
    <ScalarVariable name="obs_colav[64]" valueReference="763" causality="output" variability="continuous" initial="calculated" description="Collision-avoidance observation 64: the sonar closeness max-pooled over block (7, 2), rows 13-14 from the lowest and columns 3-4 from port">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 523 -->
    <ScalarVariable name="obs_colav[65]" valueReference="764" causality="output" variability="continuous" initial="calculated" description="Collision-avoidance observation 65: the sonar closeness max-pooled over block (7, 3), rows 13-14 from the lowest and columns 5-6 from port">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 524 -->
    <ScalarVariable name="obs_colav[66]" valueReference="765" causality="output" variability="continuous" initial="calculated" description="Collision-avoidance observation 66: the sonar closeness max-pooled over block (7, 4), rows 13-14 from the lowest and columns 7-8 from port">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 525 -->
    <ScalarVariable name="obs_colav[67]" valueReference="766" causality="output" variability="continuous" initial="calculated" description="Collision-avoidance observation 67: the sonar closeness max-pooled over block (7, 5), rows 13-14 from the lowest and columns 9-10 from port">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 526 -->
    <ScalarVariable name="obs_colav[68]" valueReference="767" causality="output" variability="continuous" initial="calculated" description="Collision-avoidance observation 68: the sonar closeness max-pooled over block (7, 6), rows 13-14 from the lowest and columns 11-12 from port">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 527 -->
    <ScalarVariable name="obs_colav[69]" valueReference="768" causality="output" variability="continuous" initial="calculated" description="Collision-avoidance observation 69: the sonar closeness max-pooled over block (7, 7), rows 13-14 from the lowest and columns 13-14 from port">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 528 -->
    <ScalarVariable name="obs_colav[70]" valueReference="769" causality="output" variability="continuous" initial="calculated" description="Collision-avoidance observation 70: the sonar closeness max-pooled over block (7, 8), rows 13-14 from the lowest and column 15 from port">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 529 -->
    <ScalarVariable name="obs_colav[71]" valueReference="770" causality="output" variability="continuous" initial="calculated" description="Collision-avoidance observation 71: the sonar closeness max-pooled over block (8, 1), row 15 from the lowest and columns 1-2 from port">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 530 -->
    <ScalarVariable name="obs_colav[72]" valueReference="771" causality="output" variability="continuous" initial="calculated" description="Collision-avoidance observation 72: the sonar closeness max-pooled over block (8, 2), row 15 from the lowest and columns 3-4 from port">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 531 -->
    <ScalarVariable name="obs_colav[73]" valueReference="772" causality="output" variability="continuous" initial="calculated" description="Collision-avoidance observation 73: the sonar closeness max-pooled over block (8, 3), row 15 from the lowest and columns 5-6 from port">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 532 -->
    <ScalarVariable name="obs_colav[74]" valueReference="773" causality="output" variability="continuous" initial="calculated" description="Collision-avoidance observation 74: the sonar closeness max-pooled over block (8, 4), row 15 from the lowest and columns 7-8 from port">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 533 -->
    <ScalarVariable name="obs_colav[75]" valueReference="774" causality="output" variability="continuous" initial="calculated" description="Collision-avoidance observation 75: the sonar closeness max-pooled over block (8, 5), row 15 from the lowest and columns 9-10 from port">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 534 -->
    <ScalarVariable name="obs_colav[76]" valueReference="775" causality="output" variability="continuous" initial="calculated" description="Collision-avoidance observation 76: the sonar closeness max-pooled over block (8, 6), row 15 from the lowest and columns 11-12 from port">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 535 -->
    <ScalarVariable name="obs_colav[77]" valueReference="776" causality="output" variability="continuous" initial="calculated" description="Collision-avoidance observation 77: the sonar closeness max-pooled over block (8, 7), row 15 from the lowest and columns 13-14 from port">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 536 -->
    <ScalarVariable name="obs_colav[78]" valueReference="777" causality="output" variability="continuous" initial="calculated" description="Collision-avoidance observation 78: the sonar closeness max-pooled over block (8, 8), row 15 from the lowest and column 15 from port">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- 537 -->
    <ScalarVariable name="chi_los" valueReference="800" causality="output" variability="continuous" initial="calculated" description="The line-of-sight course from the path alone, whatever the avoidance rule and the setpoint switches do (chi_d is what the course autopilot follows)">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- 538 -->
    <ScalarVariable name="upsilon_los" valueReference="801" causality="output" variability="continuous" initial="calculated" description="The line-of-sight elevation from the path alone, whatever the avoidance rule and the setpoint switches do">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- 539 -->
    <ScalarVariable name="collision.occurred" valueReference="802" causality="output" variability="discrete" initial="calculated" description="The vehicle's safety sphere has touched an obstacle since reset (also when it starts in one); latches. Evaluated at the end of every internal step, from the true position">
      <Boolean/>
    </ScalarVariable>
    <!-- 540 -->
    <ScalarVariable name="collision.count" valueReference="803" causality="output" variability="discrete" initial="calculated" description="Entries into the union of the obstacles' safety zones since reset (starting inside counts one)">
      <Integer/>
    </ScalarVariable>
    <!-- 541 -->
    <ScalarVariable name="collision.clearance" valueReference="804" causality="output" variability="continuous" initial="calculated" description="Distance from the safety sphere to the nearest obstacle surface, negative inside, uncapped; 1e6 with no obstacle">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- 542 -->
    <ScalarVariable name="collision.clearance_min" valueReference="805" causality="output" variability="continuous" initial="calculated" description="The least collision.clearance since reset (at the ends of the internal steps)">
      <Real unit="m"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="10" dependencies=""/>
      <Unknown index="11" dependencies=""/>
      <Unknown index="12" dependencies=""/>
      <Unknown index="13" dependencies=""/>
      <Unknown index="14" dependencies=""/>
      <Unknown index="15" dependencies=""/>
      <Unknown index="16" dependencies=""/>
      <Unknown index="17" dependencies=""/>
      <Unknown index="18" dependencies=""/>
      <Unknown index="19" dependencies=""/>
      <Unknown index="20" dependencies=""/>
      <Unknown index="21" dependencies=""/>
      <Unknown index="22" dependencies=""/>
      <Unknown index="23" dependencies=""/>
      <Unknown index="24" dependencies=""/>
      <Unknown index="25" dependencies=""/>
      <Unknown index="26" dependencies=""/>
      <Unknown index="27" dependencies=""/>
      <Unknown index="28" dependencies=""/>
      <Unknown index="29" dependencies=""/>
      <Unknown index="30" dependencies=""/>
      <Unknown index="31" dependencies=""/>
      <Unknown index="32" dependencies=""/>
      <Unknown index="33" dependencies=""/>
      <Unknown index="34" dependencies=""/>
      <Unknown index="35" dependencies=""/>
      <Unknown index="36" dependencies=""/>
      <Unknown index="37" dependencies=""/>
      <Unknown index="38" dependencies=""/>
      <Unknown index="39" dependencies=""/>
      <Unknown index="40" dependencies=""/>
      <Unknown index="41" dependencies=""/>
      <Unknown index="42" dependencies=""/>
      <Unknown index="43" dependencies=""/>
      <Unknown index="44" dependencies=""/>
      <Unknown index="45" dependencies=""/>
      <Unknown index="46" dependencies=""/>
      <Unknown index="47" dependencies=""/>
      <Unknown index="48" dependencies=""/>
      <Unknown index="49" dependencies=""/>
      <Unknown index="50" dependencies=""/>
      <Unknown index="51" dependencies=""/>
      <Unknown index="52" dependencies=""/>
      <Unknown index="53" dependencies=""/>
      <Unknown index="54" dependencies=""/>
      <Unknown index="55" dependencies=""/>
      <Unknown index="56" dependencies=""/>
      <Unknown index="57" dependencies=""/>
      <Unknown index="58" dependencies=""/>
      <Unknown index="59" dependencies=""/>
      <Unknown index="60" dependencies=""/>
      <Unknown index="61" dependencies=""/>
      <Unknown index="62" dependencies=""/>
      <Unknown index="63" dependencies=""/>
      <Unknown index="64" dependencies=""/>
      <Unknown index="65" dependencies=""/>
      <Unknown index="66" dependencies=""/>
      <Unknown index="67" dependencies=""/>
      <Unknown index="68" dependencies=""/>
      <Unknown index="69" dependencies=""/>
      <Unknown index="70" dependencies=""/>
      <Unknown index="71" dependencies=""/>
      <Unknown index="72" dependencies=""/>
      <Unknown index="73" dependencies=""/>
      <Unknown index="74" dependencies=""/>
      <Unknown index="75" dependencies=""/>
      <Unknown index="76" dependencies=""/>
      <Unknown index="77" dependencies=""/>
      <Unknown index="78" dependencies=""/>
      <Unknown index="79" dependencies=""/>
      <Unknown index="80" dependencies=""/>
      <Unknown index="81" dependencies=""/>
      <Unknown index="131" dependencies=""/>
      <Unknown index="132" dependencies=""/>
      <Unknown index="133" dependencies=""/>
      <Unknown index="134" dependencies=""/>
      <Unknown index="135" dependencies=""/>
      <Unknown index="136" dependencies=""/>
      <Unknown index="137" dependencies=""/>
      <Unknown index="138" dependencies=""/>
      <Unknown index="139" dependencies=""/>
      <Unknown index="140" dependencies=""/>
      <Unknown index="141" dependencies=""/>
      <Unknown index="142" dependencies=""/>
      <Unknown index="143" dependencies=""/>
      <Unknown index="144" dependencies=""/>
      <Unknown index="145" dependencies=""/>
      <Unknown index="234" dependencies=""/>
      <Unknown index="235" dependencies=""/>
      <Unknown index="236" dependencies=""/>
      <Unknown index="237" dependencies=""/>
      <Unknown index="238" dependencies=""/>
      <Unknown index="239" dependencies=""/>
      <Unknown index="240" dependencies=""/>
      <Unknown index="241" dependencies=""/>
      <Unknown index="242" dependencies=""/>
      <Unknown index="243" dependencies=""/>
      <Unknown index="244" dependencies=""/>
      <Unknown index="245" dependencies=""/>
      <Unknown index="246" dependencies=""/>
      <Unknown index="247" dependencies=""/>
      <Unknown index="248" dependencies=""/>
      <Unknown index="249" dependencies=""/>
      <Unknown index="250" dependencies=""/>
      <Unknown index="251" dependencies=""/>
      <Unknown index="252" dependencies=""/>
      <Unknown index="253" dependencies=""/>
      <Unknown index="254" dependencies=""/>
      <Unknown index="255" dependencies=""/>
      <Unknown index="256" dependencies=""/>
      <Unknown index="257" dependencies=""/>
      <Unknown index="258" dependencies=""/>
      <Unknown index="259" dependencies=""/>
      <Unknown index="260" dependencies=""/>
      <Unknown index="261" dependencies=""/>
      <Unknown index="262" dependencies=""/>
      <Unknown index="263" dependencies=""/>
      <Unknown index="264" dependencies=""/>
      <Unknown index="265" dependencies=""/>
      <Unknown index="266" dependencies=""/>
      <Unknown index="267" dependencies=""/>
      <Unknown index="268" dependencies=""/>
      <Unknown index="269" dependencies=""/>
      <Unknown index="270" dependencies=""/>
      <Unknown index="271" dependencies=""/>
      <Unknown index="272" dependencies=""/>
      <Unknown index="273" dependencies=""/>
      <Unknown index="274" dependencies=""/>
      <Unknown index="275" dependencies=""/>
      <Unknown index="276" dependencies=""/>
      <Unknown index="277" dependencies=""/>
      <Unknown index="278" dependencies=""/>
      <Unknown index="279" dependencies=""/>
      <Unknown index="280" dependencies=""/>
      <Unknown index="281" dependencies=""/>
      <Unknown index="282" dependencies=""/>
      <Unknown index="283" dependencies=""/>
      <Unknown index="284" dependencies=""/>
      <Unknown index="285" dependencies=""/>
      <Unknown index="286" dependencies=""/>
      <Unknown index="287" dependencies=""/>
      <Unknown index="288" dependencies=""/>
      <Unknown index="289" dependencies=""/>
      <Unknown index="290" dependencies=""/>
      <Unknown index="291" dependencies=""/>
      <Unknown index="292" dependencies=""/>
      <Unknown index="293" dependencies=""/>
      <Unknown index="294" dependencies=""/>
      <Unknown index="295" dependencies=""/>
      <Unknown index="296" dependencies=""/>
      <Unknown index="297" dependencies=""/>
      <Unknown index="298" dependencies=""/>
      <Unknown index="299" dependencies=""/>
      <Unknown index="300" dependencies=""/>
      <Unknown index="301" dependencies=""/>
      <Unknown index="302" dependencies=""/>
      <Unknown index="303" dependencies=""/>
      <Unknown index="304" dependencies=""/>
      <Unknown index="305" dependencies=""/>
      <Unknown index="306" dependencies=""/>
      <Unknown index="307" dependencies=""/>
      <Unknown index="308" dependencies=""/>
      <Unknown index="309" dependencies=""/>
      <Unknown index="310" dependencies=""/>
      <Unknown index="311" dependencies=""/>
      <Unknown index="312" dependencies=""/>
      <Unknown index="313" dependencies=""/>
      <Unknown index="314" dependencies=""/>
      <Unknown index="315" dependencies=""/>
      <Unknown index="316" dependencies=""/>
      <Unknown index="317" dependencies=""/>
      <Unknown index="318" dependencies=""/>
      <Unknown index="319" dependencies=""/>
      <Unknown index="320" dependencies=""/>
      <Unknown index="321" dependencies=""/>
      <Unknown index="322" dependencies=""/>
      <Unknown index="323" dependencies=""/>
      <Unknown index="324" dependencies=""/>
      <Unknown index="325" dependencies=""/>
      <Unknown index="326" dependencies=""/>
      <Unknown index="327" dependencies=""/>
      <Unknown index="328" dependencies=""/>
      <Unknown index="329" dependencies=""/>
      <Unknown index="330" dependencies=""/>
      <Unknown index="331" dependencies=""/>
      <Unknown index="332" dependencies=""/>
      <Unknown index="333" dependencies=""/>
      <Unknown index="334" dependencies=""/>
      <Unknown index="335" dependencies=""/>
      <Unknown index="336" dependencies=""/>
      <Unknown index="337" dependencies=""/>
      <Unknown index="338" dependencies=""/>
      <Unknown index="339" dependencies=""/>
      <Unknown index="340" dependencies=""/>
      <Unknown index="341" dependencies=""/>
      <Unknown index="342" dependencies=""/>
      <Unknown index="343" dependencies=""/>
      <Unknown index="344" dependencies=""/>
      <Unknown index="345" dependencies=""/>
      <Unknown index="346" dependencies=""/>
      <Unknown index="347" dependencies=""/>
      <Unknown index="348" dependencies=""/>
      <Unknown index="349" dependencies=""/>
      <Unknown index="350" dependencies=""/>
      <Unknown index="351" dependencies=""/>
      <Unknown index="352" dependencies=""/>
      <Unknown index="353" dependencies=""/>
      <Unknown index="354" dependencies=""/>
      <Unknown index="355" dependencies=""/>
      <Unknown index="356" dependencies=""/>
      <Unknown index="357" dependencies=""/>
      <Unknown index="358" dependencies=""/>
      <Unknown index="359" dependencies=""/>
      <Unknown index="360" dependencies=""/>
      <Unknown index="361" dependencies=""/>
      <Unknown index="362" dependencies=""/>
      <Unknown index="363" dependencies=""/>
      <Unknown index="364" dependencies=""/>
      <Unknown index="365" dependencies=""/>
      <Unknown index="366" dependencies=""/>
      <Unknown index="367" dependencies=""/>
      <Unknown index="368" dependencies=""/>
      <Unknown index="369" dependencies=""/>
      <Unknown index="370" dependencies=""/>
      <Unknown index="371" dependencies=""/>
      <Unknown index="372" dependencies=""/>
      <Unknown index="373" dependencies=""/>
      <Unknown index="374" dependencies=""/>
      <Unknown index="375" dependencies=""/>
      <Unknown index="376" dependencies=""/>
      <Unknown index="377" dependencies=""/>
      <Unknown index="378" dependencies=""/>
      <Unknown index="379" dependencies=""/>
      <Unknown index="380" dependencies=""/>
      <Unknown index="381" dependencies=""/>
      <Unknown index="382" dependencies=""/>
      <Unknown index="383" dependencies=""/>
      <Unknown index="384" dependencies=""/>
      <Unknown index="385" dependencies=""/>
      <Unknown index="386" dependencies=""/>
      <Unknown index="387" dependencies=""/>
      <Unknown index="388" dependencies=""/>
      <Unknown index="389" dependencies=""/>
      <Unknown index="390" dependencies=""/>
      <Unknown index="391" dependencies=""/>
      <Unknown index="392" dependencies=""/>
      <Unknown index="393" dependencies=""/>
      <Unknown index="394" dependencies=""/>
      <Unknown index="395" dependencies=""/>
      <Unknown index="396" dependencies=""/>
      <Unknown index="397" dependencies=""/>
      <Unknown index="398" dependencies=""/>
      <Unknown index="399" dependencies=""/>
      <Unknown index="400" dependencies=""/>
      <Unknown index="401" dependencies=""/>
      <Unknown index="402" dependencies=""/>
      <Unknown index="403" dependencies=""/>
      <Unknown index="404" dependencies=""/>
      <Unknown index="405" dependencies=""/>
      <Unknown index="406" dependencies=""/>
      <Unknown index="407" dependencies=""/>
      <Unknown index="408" dependencies=""/>
      <Unknown index="409" dependencies=""/>
      <Unknown index="410" dependencies=""/>
      <Unknown index="411" dependencies=""/>
      <Unknown index="412" dependencies=""/>
      <Unknown index="413" dependencies=""/>
      <Unknown index="414" dependencies=""/>
      <Unknown index="415" dependencies=""/>
      <Unknown index="416" dependencies=""/>
      <Unknown index="417" dependencies=""/>
      <Unknown index="418" dependencies=""/>
      <Unknown index="419" dependencies=""/>
      <Unknown index="420" dependencies=""/>
      <Unknown index="421" dependencies=""/>
      <Unknown index="422" dependencies=""/>
      <Unknown index="423" dependencies=""/>
      <Unknown index="424" dependencies=""/>
      <Unknown index="425" dependencies=""/>
      <Unknown index="426" dependencies=""/>
      <Unknown index="427" dependencies=""/>
      <Unknown index="428" dependencies=""/>
      <Unknown index="429" dependencies=""/>
      <Unknown index="430" dependencies=""/>
      <Unknown index="431" dependencies=""/>
      <Unknown index="432" dependencies=""/>
      <Unknown index="433" dependencies=""/>
      <Unknown index="434" dependencies=""/>
      <Unknown index="435" dependencies=""/>
      <Unknown index="436" dependencies=""/>
      <Unknown index="437" dependencies=""/>
      <Unknown index="438" dependencies=""/>
      <Unknown index="439" dependencies=""/>
      <Unknown index="440" dependencies=""/>
      <Unknown index="441" dependencies=""/>
      <Unknown index="442" dependencies=""/>
      <Unknown index="443" dependencies=""/>
      <Unknown index="444" dependencies=""/>
      <Unknown index="445" dependencies=""/>
      <Unknown index="446" dependencies=""/>
      <Unknown index="447" dependencies=""/>
      <Unknown index="448" dependencies=""/>
      <Unknown index="449" dependencies=""/>
      <Unknown index="450" dependencies=""/>
      <Unknown index="451" dependencies=""/>
      <Unknown index="452" dependencies=""/>
      <Unknown index="453" dependencies=""/>
      <Unknown index="454" dependencies=""/>
      <Unknown index="455" dependencies=""/>
      <Unknown index="456" dependencies=""/>
      <Unknown index="457" dependencies=""/>
      <Unknown index="458" dependencies=""/>
      <Unknown index="459" dependencies=""/>
      <Unknown index="460" dependencies=""/>
      <Unknown index="461" dependencies=""/>
      <Unknown index="462" dependencies=""/>
      <Unknown index="463" dependencies=""/>
      <Unknown index="464" dependencies=""/>
      <Unknown index="465" dependencies=""/>
      <Unknown index="466" dependencies=""/>
      <Unknown index="467" dependencies=""/>
      <Unknown index="468" dependencies=""/>
      <Unknown index="469" dependencies=""/>
      <Unknown index="470" dependencies=""/>
      <Unknown index="471" dependencies=""/>
      <Unknown index="472" dependencies=""/>
      <Unknown index="473" dependencies=""/>
      <Unknown index="474" dependencies=""/>
      <Unknown index="475" dependencies=""/>
      <Unknown index="476" dependencies=""/>
      <Unknown index="477" dependencies=""/>
      <Unknown index="478" dependencies=""/>
      <Unknown index="479" dependencies=""/>
      <Unknown index="480" dependencies=""/>
      <Unknown index="481" dependencies=""/>
      <Unknown index="482" dependencies=""/>
      <Unknown index="483" dependencies=""/>
      <Unknown index="484" dependencies=""/>
      <Unknown index="485" dependencies=""/>
      <Unknown index="486" dependencies=""/>
      <Unknown index="487" dependencies=""/>
      <Unknown index="488" dependencies=""/>
      <Unknown index="489" dependencies=""/>
      <Unknown index="490" dependencies=""/>
      <Unknown index="491" dependencies=""/>
      <Unknown index="492" dependencies=""/>
      <Unknown index="493" dependencies=""/>
      <Unknown index="494" dependencies=""/>
      <Unknown index="495" dependencies=""/>
      <Unknown index="496" dependencies=""/>
      <Unknown index="497" dependencies=""/>
      <Unknown index="498" dependencies=""/>
      <Unknown index="499" dependencies=""/>
      <Unknown index="500" dependencies=""/>
      <Unknown index="501" dependencies=""/>
      <Unknown index="502" dependencies=""/>
      <Unknown index="503" dependencies=""/>
      <Unknown index="504" dependencies=""/>
      <Unknown index="505" dependencies=""/>
      <Unknown index="506" dependencies=""/>
      <Unknown index="507" dependencies=""/>
      <Unknown index="508" dependencies=""/>
      <Unknown index="509" dependencies=""/>
      <Unknown index="510" dependencies=""/>
      <Unknown index="511" dependencies=""/>
      <Unknown index="512" dependencies=""/>
      <Unknown index="513" dependencies=""/>
      <Unknown index="514" dependencies=""/>
      <Unknown index="515" dependencies=""/>
      <Unknown index="516" dependencies=""/>
      <Unknown index="517" dependencies=""/>
      <Unknown index="518" dependencies=""/>
      <Unknown index="519" dependencies=""/>
      <Unknown index="520" dependencies=""/>
      <Unknown index="521" dependencies=""/>
      <Unknown index="522" dependencies=""/>
      <Unknown index="523" dependencies=""/>
      <Unknown index="524" dependencies=""/>
      <Unknown index="525" dependencies=""/>
      <Unknown index="526" dependencies=""/>
      <Unknown index="527" dependencies=""/>
      <Unknown index="528" dependencies=""/>
      <Unknown index="529" dependencies=""/>
      <Unknown index="530" dependencies=""/>
      <Unknown index="531" dependencies=""/>
      <Unknown index="532" dependencies=""/>
      <Unknown index="533" dependencies=""/>
      <Unknown index="534" dependencies=""/>
      <Unknown index="535" dependencies=""/>
      <Unknown index="536" dependencies=""/>
      <Unknown index="537" dependencies=""/>
      <Unknown index="538" dependencies=""/>
      <Unknown index="539" dependencies=""/>
      <Unknown index="540" dependencies=""/>
      <Unknown index="541" dependencies=""/>
      <Unknown index="542" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="10"/>
      <Unknown index="11"/>
      <Unknown index="12"/>
      <Unknown index="13"/>
      <Unknown index="14"/>
      <Unknown index="15"/>
      <Unknown index="16"/>
      <Unknown index="17"/>
      <Unknown index="18"/>
      <Unknown index="19"/>
      <Unknown index="20"/>
      <Unknown index="21"/>
      <Unknown index="22"/>
      <Unknown index="23"/>
      <Unknown index="24"/>
      <Unknown index="25"/>
      <Unknown index="26"/>
      <Unknown index="27"/>
      <Unknown index="28"/>
      <Unknown index="29"/>
      <Unknown index="30"/>
      <Unknown index="31"/>
      <Unknown index="32"/>
      <Unknown index="33"/>
      <Unknown index="34"/>
      <Unknown index="35"/>
      <Unknown index="36"/>
      <Unknown index="37"/>
      <Unknown index="38"/>
      <Unknown index="39"/>
      <Unknown index="40"/>
      <Unknown index="41"/>
      <Unknown index="42"/>
      <Unknown index="43"/>
      <Unknown index="44"/>
      <Unknown index="45"/>
      <Unknown index="46"/>
      <Unknown index="47"/>
      <Unknown index="48"/>
      <Unknown index="49"/>
      <Unknown index="50"/>
      <Unknown index="51"/>
      <Unknown index="52"/>
      <Unknown index="53"/>
      <Unknown index="54"/>
      <Unknown index="55"/>
      <Unknown index="56"/>
      <Unknown index="57"/>
      <Unknown index="58"/>
      <Unknown index="59"/>
      <Unknown index="60"/>
      <Unknown index="61"/>
      <Unknown index="62"/>
      <Unknown index="63"/>
      <Unknown index="64"/>
      <Unknown index="65"/>
      <Unknown index="66"/>
      <Unknown index="67"/>
      <Unknown index="68"/>
      <Unknown index="69"/>
      <Unknown index="70"/>
      <Unknown index="71"/>
      <Unknown index="72"/>
      <Unknown index="73"/>
      <Unknown index="74"/>
      <Unknown index="75"/>
      <Unknown index="76"/>
      <Unknown index="77"/>
      <Unknown index="78"/>
      <Unknown index="79"/>
      <Unknown index="80"/>
      <Unknown index="81"/>
      <Unknown index="87"/>
      <Unknown index="88"/>
      <Unknown index="131"/>
      <Unknown index="132"/>
      <Unknown index="133"/>
      <Unknown index="134"/>
      <Unknown index="135"/>
      <Unknown index="136"/>
      <Unknown index="137"/>
      <Unknown index="138"/>
      <Unknown index="139"/>
      <Unknown index="140"/>
      <Unknown index="141"/>
      <Unknown index="142"/>
      <Unknown index="143"/>
      <Unknown index="144"/>
      <Unknown index="145"/>
      <Unknown index="181"/>
      <Unknown index="182"/>
      <Unknown index="183"/>
      <Unknown index="184"/>
      <Unknown index="185"/>
      <Unknown index="186"/>
      <Unknown index="187"/>
      <Unknown index="188"/>
      <Unknown index="189"/>
      <Unknown index="190"/>
      <Unknown index="191"/>
      <Unknown index="192"/>
      <Unknown index="193"/>
      <Unknown index="194"/>
      <Unknown index="195"/>
      <Unknown index="196"/>
      <Unknown index="197"/>
      <Unknown index="198"/>
      <Unknown index="199"/>
      <Unknown index="200"/>
      <Unknown index="201"/>
      <Unknown index="202"/>
      <Unknown index="203"/>
      <Unknown index="204"/>
      <Unknown index="205"/>
      <Unknown index="206"/>
      <Unknown index="207"/>
      <Unknown index="224"/>
      <Unknown index="234"/>
      <Unknown index="235"/>
      <Unknown index="236"/>
      <Unknown index="237"/>
      <Unknown index="238"/>
      <Unknown index="239"/>
      <Unknown index="240"/>
      <Unknown index="241"/>
      <Unknown index="242"/>
      <Unknown index="243"/>
      <Unknown index="244"/>
      <Unknown index="245"/>
      <Unknown index="246"/>
      <Unknown index="247"/>
      <Unknown index="248"/>
      <Unknown index="249"/>
      <Unknown index="250"/>
      <Unknown index="251"/>
      <Unknown index="252"/>
      <Unknown index="253"/>
      <Unknown index="254"/>
      <Unknown index="255"/>
      <Unknown index="256"/>
      <Unknown index="257"/>
      <Unknown index="258"/>
      <Unknown index="259"/>
      <Unknown index="260"/>
      <Unknown index="261"/>
      <Unknown index="262"/>
      <Unknown index="263"/>
      <Unknown index="264"/>
      <Unknown index="265"/>
      <Unknown index="266"/>
      <Unknown index="267"/>
      <Unknown index="268"/>
      <Unknown index="269"/>
      <Unknown index="270"/>
      <Unknown index="271"/>
      <Unknown index="272"/>
      <Unknown index="273"/>
      <Unknown index="274"/>
      <Unknown index="275"/>
      <Unknown index="276"/>
      <Unknown index="277"/>
      <Unknown index="278"/>
      <Unknown index="279"/>
      <Unknown index="280"/>
      <Unknown index="281"/>
      <Unknown index="282"/>
      <Unknown index="283"/>
      <Unknown index="284"/>
      <Unknown index="285"/>
      <Unknown index="286"/>
      <Unknown index="287"/>
      <Unknown index="288"/>
      <Unknown index="289"/>
      <Unknown index="290"/>
      <Unknown index="291"/>
      <Unknown index="292"/>
      <Unknown index="293"/>
      <Unknown index="294"/>
      <Unknown index="295"/>
      <Unknown index="296"/>
      <Unknown index="297"/>
      <Unknown index="298"/>
      <Unknown index="299"/>
      <Unknown index="300"/>
      <Unknown index="301"/>
      <Unknown index="302"/>
      <Unknown index="303"/>
      <Unknown index="304"/>
      <Unknown index="305"/>
      <Unknown index="306"/>
      <Unknown index="307"/>
      <Unknown index="308"/>
      <Unknown index="309"/>
      <Unknown index="310"/>
      <Unknown index="311"/>
      <Unknown index="312"/>
      <Unknown index="313"/>
      <Unknown index="314"/>
      <Unknown index="315"/>
      <Unknown index="316"/>
      <Unknown index="317"/>
      <Unknown index="318"/>
      <Unknown index="319"/>
      <Unknown index="320"/>
      <Unknown index="321"/>
      <Unknown index="322"/>
      <Unknown index="323"/>
      <Unknown index="324"/>
      <Unknown index="325"/>
      <Unknown index="326"/>
      <Unknown index="327"/>
      <Unknown index="328"/>
      <Unknown index="329"/>
      <Unknown index="330"/>
      <Unknown index="331"/>
      <Unknown index="332"/>
      <Unknown index="333"/>
      <Unknown index="334"/>
      <Unknown index="335"/>
      <Unknown index="336"/>
      <Unknown index="337"/>
      <Unknown index="338"/>
      <Unknown index="339"/>
      <Unknown index="340"/>
      <Unknown index="341"/>
      <Unknown index="342"/>
      <Unknown index="343"/>
      <Unknown index="344"/>
      <Unknown index="345"/>
      <Unknown index="346"/>
      <Unknown index="347"/>
      <Unknown index="348"/>
      <Unknown index="349"/>
      <Unknown index="350"/>
      <Unknown index="351"/>
      <Unknown index="352"/>
      <Unknown index="353"/>
      <Unknown index="354"/>
      <Unknown index="355"/>
      <Unknown index="356"/>
      <Unknown index="357"/>
      <Unknown index="358"/>
      <Unknown index="359"/>
      <Unknown index="360"/>
      <Unknown index="361"/>
      <Unknown index="362"/>
      <Unknown index="363"/>
      <Unknown index="364"/>
      <Unknown index="365"/>
      <Unknown index="366"/>
      <Unknown index="367"/>
      <Unknown index="368"/>
      <Unknown index="369"/>
      <Unknown index="370"/>
      <Unknown index="371"/>
      <Unknown index="372"/>
      <Unknown index="373"/>
      <Unknown index="374"/>
      <Unknown index="375"/>
      <Unknown index="376"/>
      <Unknown index="377"/>
      <Unknown index="378"/>
      <Unknown index="379"/>
      <Unknown index="380"/>
      <Unknown index="381"/>
      <Unknown index="382"/>
      <Unknown index="383"/>
      <Unknown index="384"/>
      <Unknown index="385"/>
      <Unknown index="386"/>
      <Unknown index="387"/>
      <Unknown index="388"/>
      <Unknown index="389"/>
      <Unknown index="390"/>
      <Unknown index="391"/>
      <Unknown index="392"/>
      <Unknown index="393"/>
      <Unknown index="394"/>
      <Unknown index="395"/>
      <Unknown index="396"/>
      <Unknown index="397"/>
      <Unknown index="398"/>
      <Unknown index="399"/>
      <Unknown index="400"/>
      <Unknown index="401"/>
      <Unknown index="402"/>
      <Unknown index="403"/>
      <Unknown index="404"/>
      <Unknown index="405"/>
      <Unknown index="406"/>
      <Unknown index="407"/>
      <Unknown index="408"/>
      <Unknown index="409"/>
      <Unknown index="410"/>
      <Unknown index="411"/>
      <Unknown index="412"/>
      <Unknown index="413"/>
      <Unknown index="414"/>
      <Unknown index="415"/>
      <Unknown index="416"/>
      <Unknown index="417"/>
      <Unknown index="418"/>
      <Unknown index="419"/>
      <Unknown index="420"/>
      <Unknown index="421"/>
      <Unknown index="422"/>
      <Unknown index="423"/>
      <Unknown index="424"/>
      <Unknown index="425"/>
      <Unknown index="426"/>
      <Unknown index="427"/>
      <Unknown index="428"/>
      <Unknown index="429"/>
      <Unknown index="430"/>
      <Unknown index="431"/>
      <Unknown index="432"/>
      <Unknown index="433"/>
      <Unknown index="434"/>
      <Unknown index="435"/>
      <Unknown index="436"/>
      <Unknown index="437"/>
      <Unknown index="438"/>
      <Unknown index="439"/>
      <Unknown index="440"/>
      <Unknown index="441"/>
      <Unknown index="442"/>
      <Unknown index="443"/>
      <Unknown index="444"/>
      <Unknown index="445"/>
      <Unknown index="446"/>
      <Unknown index="447"/>
      <Unknown index="448"/>
      <Unknown index="449"/>
      <Unknown index="450"/>
      <Unknown index="451"/>
      <Unknown index="452"/>
      <Unknown index="453"/>
      <Unknown index="454"/>
      <Unknown index="455"/>
      <Unknown index="456"/>
      <Unknown index="457"/>
      <Unknown index="458"/>
      <Unknown index="459"/>
      <Unknown index="460"/>
      <Unknown index="461"/>
      <Unknown index="462"/>
      <Unknown index="463"/>
      <Unknown index="464"/>
      <Unknown index="465"/>
      <Unknown index="466"/>
      <Unknown index="467"/>
      <Unknown index="468"/>
      <Unknown index="469"/>
      <Unknown index="470"/>
      <Unknown index="471"/>
      <Unknown index="472"/>
      <Unknown index="473"/>
      <Unknown index="474"/>
      <Unknown index="475"/>
      <Unknown index="476"/>
      <Unknown index="477"/>
      <Unknown index="478"/>
      <Unknown index="479"/>
      <Unknown index="480"/>
      <Unknown index="481"/>
      <Unknown index="482"/>
      <Unknown index="483"/>
      <Unknown index="484"/>
      <Unknown index="485"/>
      <Unknown index="486"/>
      <Unknown index="487"/>
      <Unknown index="488"/>
      <Unknown index="489"/>
      <Unknown index="490"/>
      <Unknown index="491"/>
      <Unknown index="492"/>
      <Unknown index="493"/>
      <Unknown index="494"/>
      <Unknown index="495"/>
      <Unknown index="496"/>
      <Unknown index="497"/>
      <Unknown index="498"/>
      <Unknown index="499"/>
      <Unknown index="500"/>
      <Unknown index="501"/>
      <Unknown index="502"/>
      <Unknown index="503"/>
      <Unknown index="504"/>
      <Unknown index="505"/>
      <Unknown index="506"/>
      <Unknown index="507"/>
      <Unknown index="508"/>
      <Unknown index="509"/>
      <Unknown index="510"/>
      <Unknown index="511"/>
      <Unknown index="512"/>
      <Unknown index="513"/>
      <Unknown index="514"/>
      <Unknown index="515"/>
      <Unknown index="516"/>
      <Unknown index="517"/>
      <Unknown index="518"/>
      <Unknown index="519"/>
      <Unknown index="520"/>
      <Unknown index="521"/>
      <Unknown index="522"/>
      <Unknown index="523"/>
      <Unknown index="524"/>
      <Unknown index="525"/>
      <Unknown index="526"/>
      <Unknown index="527"/>
      <Unknown index="528"/>
      <Unknown index="529"/>
      <Unknown index="530"/>
      <Unknown index="531"/>
      <Unknown index="532"/>
      <Unknown index="533"/>
      <Unknown index="534"/>
      <Unknown index="535"/>
      <Unknown index="536"/>
      <Unknown index="537"/>
      <Unknown index="538"/>
      <Unknown index="539"/>
      <Unknown index="540"/>
      <Unknown index="541"/>
      <Unknown index="542"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
