<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="MpsTank" guid="{6d3c1f0e-5b1a-4c7e-9a52-8f3e2b7d4a10}" description="2D MPS sloshing tank: tank displacement in, wall pressures, force and moment out" generationTool="mps-tank 0.1.0" version="0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="MpsTank" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="kg/m3">
      <BaseUnit kg="1" m="-3"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="m2/s">
      <BaseUnit m="2" s="-1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="J">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="PressureScheme">
      <Enumeration>
        <Item name="standard" value="0" description="Koshizuka &amp; Oka (1996), textbook form"/>
        <Item name="improved" value="1" description="Mixed source, particle shifting"/>
        <Item name="smooth" value="2" description="Improved with kernel 2.6, pair collision, feedback time 0.02 s"/>
        <Item name="impact" value="3" description="Improved with kernel 2.4, pair collision, sound speed 8.4 sqrt(g h)"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="TankModel">
      <Enumeration>
        <Item name="particles" value="0" description="MPS particle model"/>
        <Item name="linear" value="1" description="Linear modal potential-flow model"/>
        <Item name="shallow" value="2" description="Nonlinear shallow-water model with bores"/>
      </Enumeration>
    </SimpleType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Invalid calls, bad arguments and failed steps"/>
    <Category name="logStatusWarning" description="Questionable inputs and recoverable problems"/>
    <Category name="logSolver" description="Solver diagnostics after each step"/>
    <Category name="logCalls" description="Every FMI call"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="10" stepSize="0.01"/>
  <ModelVariables>
    <ScalarVariable name="tank.length" valueReference="1" description="Inner tank length along x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="tank.height" valueReference="2" description="Inner tank height along z (closed roof)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.6"/>
    </ScalarVariable>
    <ScalarVariable name="tank.breadth" valueReference="3" description="Out-of-plane breadth: forces and moments are for this breadth" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.depth" valueReference="4" description="Fill depth" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.column_length" valueReference="5" description="Fluid column length from the left wall (0 = whole tank; otherwise a dam break)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.density" valueReference="6" description="Liquid density" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" start="1000"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.viscosity" valueReference="7" description="Kinematic viscosity" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2/s" start="0.000001"/>
    </ScalarVariable>
    <ScalarVariable name="gravity" valueReference="8" description="Gravitational acceleration, along inertial -z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="9.81"/>
    </ScalarVariable>
    <ScalarVariable name="pivot.x_from_centre" valueReference="22" description="Rotation pivot&apos;s distance from the tank&apos;s centre line along x (0: centred)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pivot.z" valueReference="10" description="Rotation pivot&apos;s height above the tank bottom (negative: below it, as a ship&apos;s roll axis)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tank.shape" valueReference="1" description="Inner cross-section: rectangle; chamfered LOWER UPPER (45-degree chamfer legs, m; or LX LZ UX UZ); polygon X Z, X Z, ... (spanning the box)" causality="parameter" variability="fixed" initial="exact">
      <String start="rectangle"/>
    </ScalarVariable>
    <ScalarVariable name="tank.internals" valueReference="2" description="Solids in the tank, &apos;;&apos; between them: baffle X1 Z1 X2 Z2 THICKNESS (m); obstacle X Z, X Z, ... (particle model only)" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <ScalarVariable name="particle.spacing" valueReference="11" description="Initial particle spacing l0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="solver.scheme" valueReference="13" description="Pressure scheme: 0 standard, 1 improved (fastest), 2 smooth (quiet wall pressure), 3 impact (impact peaks); README, Choosing the fidelity and the settings" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="PressureScheme" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="solver.courant" valueReference="12" description="Courant number of the sub-step: larger is faster, until the scheme breaks (docs/stability.md)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.01" max="2" start="0.2"/>
    </ScalarVariable>
    <ScalarVariable name="solver.sound_speed" valueReference="18" description="Artificial sound speed of the liquid (0: the scheme&apos;s own: water&apos;s compressibility, in impact 8.4 sqrt(g h)); docs/validation.md#impact-pressures" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="solver.pair_collision" valueReference="19" description="Dynamic pair collision onset in spacings, 1 as published (0: the scheme&apos;s own, on in smooth and impact; -1: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="solver.kernel_radius" valueReference="20" description="Kernel radius in spacings, 2.1 to 3.1 (0: the scheme&apos;s own: 2.1 standard and improved, 2.6 smooth, 2.4 impact)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="solver.density_feedback_time" valueReference="21" description="Time over which the density feedback restores the rest density (0: the scheme&apos;s own, 0.02 s in smooth, else a fixed share per sub-step)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="solver.threads" valueReference="14" description="Worker threads of this instance (0 = one per core); results are bit-identical for a given count" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0"/>
    </ScalarVariable>
    <ScalarVariable name="solver.model" valueReference="15" description="Fidelity: 0 particles (MPS, violent flow), 1 linear (modal potential flow, smooth sloshing), 2 shallow (shallow-water equations, bores in shallow fills)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="TankModel" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="linear.modes" valueReference="16" description="Natural sloshing modes of the linear model" causality="parameter" variability="fixed" initial="exact">
      <Integer start="16"/>
    </ScalarVariable>
    <ScalarVariable name="linear.damping" valueReference="17" description="Modal damping ratio of the linear model; negative: the laminar boundary-layer estimate for this tank (Keulegan 1959), walls and bottom" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="shallow.cells" valueReference="23" description="Cells along the tank of the shallow-water model" causality="parameter" variability="fixed" initial="exact">
      <Integer start="64"/>
    </ScalarVariable>
    <ScalarVariable name="shallow.friction" valueReference="24" description="Friction coefficient c_f of the shallow-water model&apos;s wall shear c_f u; negative: the laminar boundary layer of the first mode, sqrt(nu omega_1 / 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="shallow.dispersion" valueReference="25" description="The shallow-water model&apos;s non-hydrostatic term: 1 the Green-Naghdi dispersive correction (waves at their linear-theory speed to k h of about 1), 0 none (the hydrostatic Saint-Venant equations)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0"/>
    </ScalarVariable>
    <ScalarVariable name="sensor[1].x" valueReference="100" description="Sensor position on a wall, tank frame x (-1: its default place for this tank, README)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="sensor[2].x" valueReference="102" description="Sensor position on a wall, tank frame x (-1: its default place for this tank, README)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="sensor[3].x" valueReference="104" description="Sensor position on a wall, tank frame x (-1: its default place for this tank, README)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="sensor[4].x" valueReference="106" description="Sensor position on a wall, tank frame x (-1: its default place for this tank, README)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="sensor[5].x" valueReference="108" description="Sensor position on a wall, tank frame x (-1: its default place for this tank, README)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="sensor[6].x" valueReference="110" description="Sensor position on a wall, tank frame x (-1: its default place for this tank, README)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="sensor[7].x" valueReference="112" description="Sensor position on a wall, tank frame x (-1: its default place for this tank, README)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="sensor[8].x" valueReference="114" description="Sensor position on a wall, tank frame x (-1: its default place for this tank, README)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="sensor[1].z" valueReference="101" description="Sensor position on a wall, tank frame z (-1: its default place for this tank, README)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="sensor[2].z" valueReference="103" description="Sensor position on a wall, tank frame z (-1: its default place for this tank, README)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="sensor[3].z" valueReference="105" description="Sensor position on a wall, tank frame z (-1: its default place for this tank, README)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="sensor[4].z" valueReference="107" description="Sensor position on a wall, tank frame z (-1: its default place for this tank, README)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="sensor[5].z" valueReference="109" description="Sensor position on a wall, tank frame z (-1: its default place for this tank, README)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="sensor[6].z" valueReference="111" description="Sensor position on a wall, tank frame z (-1: its default place for this tank, README)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="sensor[7].z" valueReference="113" description="Sensor position on a wall, tank frame z (-1: its default place for this tank, README)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="sensor[8].z" valueReference="115" description="Sensor position on a wall, tank frame z (-1: its default place for this tank, README)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="sensor[1].size" valueReference="130" description="Sensing face along the wall, centred on the point (a transducer&apos;s diameter); the wall pressure is averaged over it. 0: one particle spacing" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="sensor[2].size" valueReference="131" description="Sensing face along the wall, centred on the point (a transducer&apos;s diameter); the wall pressure is averaged over it. 0: one particle spacing" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="sensor[3].size" valueReference="132" description="Sensing face along the wall, centred on the point (a transducer&apos;s diameter); the wall pressure is averaged over it. 0: one particle spacing" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="sensor[4].size" valueReference="133" description="Sensing face along the wall, centred on the point (a transducer&apos;s diameter); the wall pressure is averaged over it. 0: one particle spacing" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="sensor[5].size" valueReference="134" description="Sensing face along the wall, centred on the point (a transducer&apos;s diameter); the wall pressure is averaged over it. 0: one particle spacing" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="sensor[6].size" valueReference="135" description="Sensing face along the wall, centred on the point (a transducer&apos;s diameter); the wall pressure is averaged over it. 0: one particle spacing" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="sensor[7].size" valueReference="136" description="Sensing face along the wall, centred on the point (a transducer&apos;s diameter); the wall pressure is averaged over it. 0: one particle spacing" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="sensor[8].size" valueReference="137" description="Sensing face along the wall, centred on the point (a transducer&apos;s diameter); the wall pressure is averaged over it. 0: one particle spacing" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="gauge[1].x" valueReference="120" description="Wave gauge position, tank frame x (-1: its default place for this tank, README)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="gauge[2].x" valueReference="121" description="Wave gauge position, tank frame x (-1: its default place for this tank, README)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="gauge[3].x" valueReference="122" description="Wave gauge position, tank frame x (-1: its default place for this tank, README)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="gauge[4].x" valueReference="123" description="Wave gauge position, tank frame x (-1: its default place for this tank, README)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="motion.x" valueReference="200" description="Displacement of the tank origin along inertial x (sway/surge)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="motion.z" valueReference="201" description="Displacement of the tank origin along inertial z (heave)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="motion.theta" valueReference="202" description="Rotation about the pivot (roll/pitch), positive turns +x toward +z" causality="input" variability="continuous">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="sensor[1].p" valueReference="300" description="Gauge pressure at the end of the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="sensor[2].p" valueReference="303" description="Gauge pressure at the end of the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="sensor[3].p" valueReference="306" description="Gauge pressure at the end of the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="sensor[4].p" valueReference="309" description="Gauge pressure at the end of the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="sensor[5].p" valueReference="312" description="Gauge pressure at the end of the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="sensor[6].p" valueReference="315" description="Gauge pressure at the end of the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="sensor[7].p" valueReference="318" description="Gauge pressure at the end of the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="sensor[8].p" valueReference="321" description="Gauge pressure at the end of the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="sensor[1].p_max" valueReference="301" description="Maximum pressure over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="sensor[2].p_max" valueReference="304" description="Maximum pressure over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="sensor[3].p_max" valueReference="307" description="Maximum pressure over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="sensor[4].p_max" valueReference="310" description="Maximum pressure over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="sensor[5].p_max" valueReference="313" description="Maximum pressure over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="sensor[6].p_max" valueReference="316" description="Maximum pressure over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="sensor[7].p_max" valueReference="319" description="Maximum pressure over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="sensor[8].p_max" valueReference="322" description="Maximum pressure over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="sensor[1].p_mean" valueReference="302" description="Mean pressure over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="sensor[2].p_mean" valueReference="305" description="Mean pressure over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="sensor[3].p_mean" valueReference="308" description="Mean pressure over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="sensor[4].p_mean" valueReference="311" description="Mean pressure over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="sensor[5].p_mean" valueReference="314" description="Mean pressure over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="sensor[6].p_mean" valueReference="317" description="Mean pressure over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="sensor[7].p_mean" valueReference="320" description="Mean pressure over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="sensor[8].p_mean" valueReference="323" description="Mean pressure over the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="force.x" valueReference="330" description="Force of the fluid on the tank, tank frame x (mean over the step)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="force.z" valueReference="331" description="Force of the fluid on the tank, tank frame z (mean over the step)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="moment.y" valueReference="332" description="Moment of the fluid on the tank about the pivot, positive as theta (mean over the step)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="internal[1].force_x" valueReference="410" description="Force of the fluid on the k-th of tank.internals (a baffle&apos;s load), tank frame x, mean over the step; part of force.x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="internal[2].force_x" valueReference="413" description="Force of the fluid on the k-th of tank.internals (a baffle&apos;s load), tank frame x, mean over the step; part of force.x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="internal[3].force_x" valueReference="416" description="Force of the fluid on the k-th of tank.internals (a baffle&apos;s load), tank frame x, mean over the step; part of force.x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="internal[4].force_x" valueReference="419" description="Force of the fluid on the k-th of tank.internals (a baffle&apos;s load), tank frame x, mean over the step; part of force.x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="internal[1].force_z" valueReference="411" description="Force of the fluid on the k-th internal, tank frame z (mean over the step)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="internal[2].force_z" valueReference="414" description="Force of the fluid on the k-th internal, tank frame z (mean over the step)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="internal[3].force_z" valueReference="417" description="Force of the fluid on the k-th internal, tank frame z (mean over the step)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="internal[4].force_z" valueReference="420" description="Force of the fluid on the k-th internal, tank frame z (mean over the step)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="internal[1].moment_y" valueReference="412" description="Moment of that force about the pivot, positive as theta (mean over the step)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="internal[2].moment_y" valueReference="415" description="Moment of that force about the pivot, positive as theta (mean over the step)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="internal[3].moment_y" valueReference="418" description="Moment of that force about the pivot, positive as theta (mean over the step)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="internal[4].moment_y" valueReference="421" description="Moment of that force about the pivot, positive as theta (mean over the step)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="gauge[1].elevation" valueReference="340" description="Free-surface elevation above the tank bottom" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="gauge[2].elevation" valueReference="341" description="Free-surface elevation above the tank bottom" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="gauge[3].elevation" valueReference="342" description="Free-surface elevation above the tank bottom" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="gauge[4].elevation" valueReference="343" description="Free-surface elevation above the tank bottom" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="profile[1].elevation" valueReference="370" description="Free-surface elevation above the bottom at x = (k - 0.5) tank.length / 16: the surface profile" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="profile[2].elevation" valueReference="371" description="Free-surface elevation above the bottom at x = (k - 0.5) tank.length / 16: the surface profile" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="profile[3].elevation" valueReference="372" description="Free-surface elevation above the bottom at x = (k - 0.5) tank.length / 16: the surface profile" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="profile[4].elevation" valueReference="373" description="Free-surface elevation above the bottom at x = (k - 0.5) tank.length / 16: the surface profile" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="profile[5].elevation" valueReference="374" description="Free-surface elevation above the bottom at x = (k - 0.5) tank.length / 16: the surface profile" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="profile[6].elevation" valueReference="375" description="Free-surface elevation above the bottom at x = (k - 0.5) tank.length / 16: the surface profile" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="profile[7].elevation" valueReference="376" description="Free-surface elevation above the bottom at x = (k - 0.5) tank.length / 16: the surface profile" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="profile[8].elevation" valueReference="377" description="Free-surface elevation above the bottom at x = (k - 0.5) tank.length / 16: the surface profile" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="profile[9].elevation" valueReference="378" description="Free-surface elevation above the bottom at x = (k - 0.5) tank.length / 16: the surface profile" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="profile[10].elevation" valueReference="379" description="Free-surface elevation above the bottom at x = (k - 0.5) tank.length / 16: the surface profile" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="profile[11].elevation" valueReference="380" description="Free-surface elevation above the bottom at x = (k - 0.5) tank.length / 16: the surface profile" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="profile[12].elevation" valueReference="381" description="Free-surface elevation above the bottom at x = (k - 0.5) tank.length / 16: the surface profile" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="profile[13].elevation" valueReference="382" description="Free-surface elevation above the bottom at x = (k - 0.5) tank.length / 16: the surface profile" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="profile[14].elevation" valueReference="383" description="Free-surface elevation above the bottom at x = (k - 0.5) tank.length / 16: the surface profile" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="profile[15].elevation" valueReference="384" description="Free-surface elevation above the bottom at x = (k - 0.5) tank.length / 16: the surface profile" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="profile[16].elevation" valueReference="385" description="Free-surface elevation above the bottom at x = (k - 0.5) tank.length / 16: the surface profile" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="frozen.force.x" valueReference="390" description="force.x of the liquid as a rigid mass moving with the tank (mean over the step); force.x minus it is the sloshing&apos;s" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="frozen.force.z" valueReference="391" description="force.z of the liquid as a rigid mass moving with the tank (mean over the step): its weight and inertia" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="frozen.moment.y" valueReference="392" description="moment.y of the liquid as a rigid mass moving with the tank (mean over the step); moment.y minus it is the sloshing&apos;s" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="linear.damping_ratio" valueReference="362" description="Damping ratio of the linear model&apos;s first mode as used (the laminar estimate unless linear.damping is set; 0 for particles, which damp by their dynamics)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="shallow.dispersion_error" valueReference="363" description="How far the fill is from the shallow-water model&apos;s range: its first-mode frequency (with shallow.dispersion as set) over linear theory&apos;s, less one (warned beyond +-0.05)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.mass" valueReference="360" description="Fluid mass the model carries, for tank.breadth (density x filled area x breadth)" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="wave.steepness" valueReference="361" description="Run-up at the end walls times max(pi / tank.length, 1 / fluid.depth): linear theory holds below 0.1 (docs/fidelity.md)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="solver.max_courant" valueReference="350" description="Largest Courant number in the last communication step" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="solver.min_pair_distance" valueReference="351" description="Smallest fluid pair distance over l0 in the last communication step (clustering if far below 1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="solver.fluid_particles" valueReference="400" description="Fluid particles inside the tank" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="solver.substeps" valueReference="401" description="Sub-steps taken in the last communication step" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="solver.ppe_iterations" valueReference="402" description="PCG iterations in the last communication step" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="solver.wall_contacts" valueReference="403" description="Fluid particles the wall guard put back inside the tank in the last step (0 in calm flow; many: lower solver.courant)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="solver.healthy" valueReference="410" description="False once a step failed" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="energy.kinetic" valueReference="430" description="Kinetic energy of the fluid at the end of the step, inertial frame, for tank.breadth (particle model)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="energy.potential" valueReference="431" description="Potential energy of the fluid above the inertial z = 0 at the end of the step (particle model)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="energy.work[1]" valueReference="432" description="Energy change over the step by ingredient k (1 viscosity, 2 pressure with gravity&apos;s prediction, 3 collision guard, 4 shifting, 5 pair collision, 6 wall guard); they sum to the change (particles)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="energy.work[2]" valueReference="433" description="Energy change over the step by ingredient k (1 viscosity, 2 pressure with gravity&apos;s prediction, 3 collision guard, 4 shifting, 5 pair collision, 6 wall guard); they sum to the change (particles)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="energy.work[3]" valueReference="434" description="Energy change over the step by ingredient k (1 viscosity, 2 pressure with gravity&apos;s prediction, 3 collision guard, 4 shifting, 5 pair collision, 6 wall guard); they sum to the change (particles)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="energy.work[4]" valueReference="435" description="Energy change over the step by ingredient k (1 viscosity, 2 pressure with gravity&apos;s prediction, 3 collision guard, 4 shifting, 5 pair collision, 6 wall guard); they sum to the change (particles)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="energy.work[5]" valueReference="436" description="Energy change over the step by ingredient k (1 viscosity, 2 pressure with gravity&apos;s prediction, 3 collision guard, 4 shifting, 5 pair collision, 6 wall guard); they sum to the change (particles)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="energy.work[6]" valueReference="437" description="Energy change over the step by ingredient k (1 viscosity, 2 pressure with gravity&apos;s prediction, 3 collision guard, 4 shifting, 5 pair collision, 6 wall guard); they sum to the change (particles)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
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
      <Unknown index="82"/>
      <Unknown index="83"/>
      <Unknown index="84"/>
      <Unknown index="85"/>
      <Unknown index="86"/>
      <Unknown index="87"/>
      <Unknown index="88"/>
      <Unknown index="89"/>
      <Unknown index="90"/>
      <Unknown index="91"/>
      <Unknown index="92"/>
      <Unknown index="93"/>
      <Unknown index="94"/>
      <Unknown index="95"/>
      <Unknown index="96"/>
      <Unknown index="97"/>
      <Unknown index="98"/>
      <Unknown index="99"/>
      <Unknown index="100"/>
      <Unknown index="101"/>
      <Unknown index="102"/>
      <Unknown index="103"/>
      <Unknown index="104"/>
      <Unknown index="105"/>
      <Unknown index="106"/>
      <Unknown index="107"/>
      <Unknown index="108"/>
      <Unknown index="109"/>
      <Unknown index="110"/>
      <Unknown index="111"/>
      <Unknown index="112"/>
      <Unknown index="113"/>
      <Unknown index="114"/>
      <Unknown index="115"/>
      <Unknown index="116"/>
      <Unknown index="117"/>
      <Unknown index="118"/>
      <Unknown index="119"/>
      <Unknown index="120"/>
      <Unknown index="121"/>
      <Unknown index="122"/>
      <Unknown index="123"/>
      <Unknown index="124"/>
      <Unknown index="125"/>
      <Unknown index="126"/>
      <Unknown index="127"/>
      <Unknown index="128"/>
      <Unknown index="129"/>
      <Unknown index="130"/>
      <Unknown index="131"/>
      <Unknown index="132"/>
      <Unknown index="133"/>
      <Unknown index="134"/>
      <Unknown index="135"/>
      <Unknown index="136"/>
      <Unknown index="137"/>
      <Unknown index="138"/>
    </Outputs>
    <InitialUnknowns>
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
      <Unknown index="82"/>
      <Unknown index="83"/>
      <Unknown index="84"/>
      <Unknown index="85"/>
      <Unknown index="86"/>
      <Unknown index="87"/>
      <Unknown index="88"/>
      <Unknown index="89"/>
      <Unknown index="90"/>
      <Unknown index="91"/>
      <Unknown index="92"/>
      <Unknown index="93"/>
      <Unknown index="94"/>
      <Unknown index="95"/>
      <Unknown index="96"/>
      <Unknown index="97"/>
      <Unknown index="98"/>
      <Unknown index="99"/>
      <Unknown index="100"/>
      <Unknown index="101"/>
      <Unknown index="102"/>
      <Unknown index="103"/>
      <Unknown index="104"/>
      <Unknown index="105"/>
      <Unknown index="106"/>
      <Unknown index="107"/>
      <Unknown index="108"/>
      <Unknown index="109"/>
      <Unknown index="110"/>
      <Unknown index="111"/>
      <Unknown index="112"/>
      <Unknown index="113"/>
      <Unknown index="114"/>
      <Unknown index="115"/>
      <Unknown index="116"/>
      <Unknown index="117"/>
      <Unknown index="118"/>
      <Unknown index="119"/>
      <Unknown index="120"/>
      <Unknown index="121"/>
      <Unknown index="122"/>
      <Unknown index="123"/>
      <Unknown index="124"/>
      <Unknown index="125"/>
      <Unknown index="126"/>
      <Unknown index="127"/>
      <Unknown index="128"/>
      <Unknown index="129"/>
      <Unknown index="130"/>
      <Unknown index="131"/>
      <Unknown index="132"/>
      <Unknown index="133"/>
      <Unknown index="134"/>
      <Unknown index="135"/>
      <Unknown index="136"/>
      <Unknown index="137"/>
      <Unknown index="138"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
