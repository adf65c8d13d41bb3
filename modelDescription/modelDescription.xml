<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="auv_fmu" guid="{0dce944e-3d68-8db0-bf22-f753b072ed30}"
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
    <ScalarVariable name="chi_d" valueReference="125" causality="output" variability="continuous" initial="calculated" description="Desired course: the line-of-sight course from the measured position (measured.*), or the input chi_d_cmd while setpoint.course_external">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- 36 -->
    <ScalarVariable name="upsilon_d" valueReference="126" causality="output" variability="continuous" initial="calculated" description="Desired elevation: the line-of-sight elevation from the measured position (measured.*), or the input upsilon_d_cmd while setpoint.elevation_external">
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
