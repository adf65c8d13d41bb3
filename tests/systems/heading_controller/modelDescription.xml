<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="heading_controller" guid="{5f3b1c2e-8a47-4d19-b6e0-7c2a9d4e1f38}"
  description="PD heading controller for the auv_fmu vehicle: delta_r = clamp(-kp*ssa(psi_d - psi) + kd*r, -pi/6, pi/6). A positive rudder turns the vehicle to port (reduces psi). Sampled: delta_r is computed at the start of each step from the inputs set for it and held as the output at the end of the step"
  author="auv-fmu developers" version="0.1.0" license="MIT" generationTool="hand-written C (tests/systems/heading_controller)"
  variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="heading_controller" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true"
    canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false"
    canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="false"
    canSerializeFMUstate="false" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1"/>
    <Unit name="s"><BaseUnit s="1"/></Unit>
    <Unit name="rad"><BaseUnit rad="1"/><DisplayUnit name="deg" factor="57.29577951308232"/></Unit>
    <Unit name="rad/s"><BaseUnit rad="1" s="-1"/><DisplayUnit name="deg/s" factor="57.29577951308232"/></Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Events (none are generated)"/>
    <Category name="logStatusWarning" description="Calls that return fmi2Warning or fmi2Discard"/>
    <Category name="logStatusError" description="Calls that return fmi2Error; always reported"/>
    <Category name="logAll" description="Everything"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="60" stepSize="0.1"/>
  <ModelVariables>
    <!-- 1 -->
    <ScalarVariable name="psi" valueReference="1" causality="input" variability="continuous" description="Heading (yaw angle) of the vehicle">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <!-- 2 -->
    <ScalarVariable name="r" valueReference="2" causality="input" variability="continuous" description="Yaw rate of the vehicle">
      <Real unit="rad/s" displayUnit="deg/s" start="0"/>
    </ScalarVariable>
    <!-- 3 -->
    <ScalarVariable name="delta_r" valueReference="3" causality="output" variability="continuous" initial="calculated" description="Rudder command in [-pi/6, pi/6]; positive turns the vehicle to port">
      <Real unit="rad" displayUnit="deg" min="-0.5235987755982988" max="0.5235987755982988"/>
    </ScalarVariable>
    <!-- 4 -->
    <ScalarVariable name="psi_d" valueReference="4" causality="parameter" variability="tunable" description="Heading setpoint; a new value acts from the next step">
      <Real unit="rad" displayUnit="deg" start="0.5"/>
    </ScalarVariable>
    <!-- 5 -->
    <ScalarVariable name="kp" valueReference="5" causality="parameter" variability="tunable" description="Proportional gain: rudder angle per heading error (rad/rad)">
      <Real unit="1" start="1"/>
    </ScalarVariable>
    <!-- 6 -->
    <ScalarVariable name="kd" valueReference="6" causality="parameter" variability="tunable" description="Derivative gain: rudder angle per yaw rate (rad per rad/s)">
      <Real unit="s" start="2"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <!-- Sampled: after initialization delta_r changes only in fmi2DoStep, so no input feeds through directly. -->
      <Unknown index="3" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="3" dependencies="1 2 4 5 6" dependenciesKind="dependent dependent dependent dependent dependent"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
