<?xml version="1.0" encoding="UTF-8"?>
<OspModelDescription xmlns="http://opensimulationplatform.com/MSMI/OSPModelDescription" version="0.1">
  <UnitDefinitions>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
  </UnitDefinitions>
  <VariableGroups>
    <AngularMechanicalQuasiPort name="tank.roll">
      <Torque name="tank.roll.effort">
        <Variable ref="moment.y" unit="N.m"/>
      </Torque>
      <AngularDisplacement name="tank.roll.displacement">
        <Variable ref="motion.theta" unit="rad"/>
      </AngularDisplacement>
    </AngularMechanicalQuasiPort>
    <LinearMechanicalQuasiPort name="tank.translation">
      <Force name="tank.translation.effort">
        <Variable ref="force.x" unit="N"/>
        <Variable ref="force.z" unit="N"/>
      </Force>
      <LinearDisplacement name="tank.translation.displacement">
        <Variable ref="motion.x" unit="m"/>
        <Variable ref="motion.z" unit="m"/>
      </LinearDisplacement>
    </LinearMechanicalQuasiPort>
  </VariableGroups>
</OspModelDescription>
