<?xml version="1.0" encoding="UTF-8"?>
<OspModelDescription xmlns="http://opensimulationplatform.com/MSMI/OSPModelDescription" version="0.1">
  <UnitDefinitions>
    <Unit name="rad">
      <BaseUnit rad="1"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
  </UnitDefinitions>
  <VariableGroups>
    <AngularMechanicalQuasiPort name="ship.roll">
      <Torque name="ship.roll.effort">
        <Variable ref="tank.moment" unit="N.m"/>
      </Torque>
      <AngularDisplacement name="ship.roll.displacement">
        <Variable ref="roll.theta" unit="rad"/>
      </AngularDisplacement>
    </AngularMechanicalQuasiPort>
  </VariableGroups>
</OspModelDescription>
