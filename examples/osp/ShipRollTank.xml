<?xml version="1.0" encoding="UTF-8"?>
<!-- A ship (ShipRoll) with an anti-roll tank (MpsTank), 10 ms steps, wired by OSP-IS port:
     ship.roll and tank.roll are AngularMechanicalQuasiPorts (declared in each model's
     <model>_OspModelDescription.xml beside the FMU), so one group connection carries the roll
     angle to the tank and the tank's moment back to the ship. FMU paths are relative to this
     file. -->
<OspSystemStructure xmlns="http://opensimulationplatform.com/MSMI/OSPSystemStructure" version="0.1">
  <StartTime>0.0</StartTime>
  <BaseStepSize>0.01</BaseStepSize>
  <Algorithm>fixedStep</Algorithm>
  <Simulators>
    <Simulator name="ship" source="../../target/fmu/ShipRoll.fmu" stepSize="0.01"/>
    <Simulator name="tank" source="../../target/fmu/MpsTank.fmu" stepSize="0.01">
      <InitialValues>
        <InitialValue variable="fluid.depth">
          <Real value="0.1"/>
        </InitialValue>
      </InitialValues>
    </Simulator>
  </Simulators>
  <Connections>
    <VariableGroupConnection>
      <VariableGroup simulator="ship" name="ship.roll"/>
      <VariableGroup simulator="tank" name="tank.roll"/>
    </VariableGroupConnection>
  </Connections>
</OspSystemStructure>
