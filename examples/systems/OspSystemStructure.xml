<?xml version='1.0' encoding='UTF-8'?>
<OspSystemStructure xmlns="http://opensimulationplatform.com/MSMI/OSPSystemStructure" version="0.1">
  <StartTime>0.0</StartTime>
  <EndTime>60.0</EndTime>
  <BaseStepSize>0.1</BaseStepSize>
  <Algorithm>fixedStep</Algorithm>
  <Simulators>
    <Simulator name="vehicle" source="auv_fmu.fmu">
      <InitialValues>
        <InitialValue variable="autopilot.rudder">
          <Boolean value="false" />
        </InitialValue>
      </InitialValues>
    </Simulator>
    <Simulator name="controller" source="heading_controller.fmu">
      <InitialValues>
        <InitialValue variable="psi_d">
          <Real value="0.5" />
        </InitialValue>
        <InitialValue variable="kp">
          <Real value="1.0" />
        </InitialValue>
        <InitialValue variable="kd">
          <Real value="2.0" />
        </InitialValue>
      </InitialValues>
    </Simulator>
  </Simulators>
  <Connections>
    <VariableConnection>
      <Variable simulator="vehicle" name="psi" />
      <Variable simulator="controller" name="psi" />
    </VariableConnection>
    <VariableConnection>
      <Variable simulator="vehicle" name="r" />
      <Variable simulator="controller" name="r" />
    </VariableConnection>
    <VariableConnection>
      <Variable simulator="controller" name="delta_r" />
      <Variable simulator="vehicle" name="delta_r" />
    </VariableConnection>
  </Connections>
</OspSystemStructure>
