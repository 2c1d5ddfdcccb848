<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="CoGiRo imperfect sensors" guid="{d41ecac3-8905-d26c-b82f-3fb9bfbf28a3}" description="Encoder quantisation, seeded measurement noise and a delay of whole communication steps on the pose, pose rate, winch angles and winch speeds of CoGiRo; every effect off by default" author="cogiro-fmi contributors" version="0.1.0" license="MIT OR Apache-2.0" generationTool="fmi2-export (cogiro-fmi 0.1.0)" generationDateAndTime="2026-12-14T00:00:00Z" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="cogiro_sensors" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
      <DisplayUnit name="deg/s2" factor="57.29577951308232"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N.m.s/rad">
      <BaseUnit kg="1" m="2" s="-1" rad="-1"/>
    </Unit>
    <Unit name="N.s">
      <BaseUnit kg="1" m="1" s="-1"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="kg.m">
      <BaseUnit kg="1" m="1"/>
    </Unit>
    <Unit name="kg/m">
      <BaseUnit kg="1" m="-1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="m/rad">
      <BaseUnit m="1" rad="-1"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Log events"/>
    <Category name="logStatusWarning" description="Log messages with status fmi2Warning"/>
    <Category name="logStatusDiscard" description="Log messages with status fmi2Discard"/>
    <Category name="logStatusError" description="Log messages with status fmi2Error"/>
    <Category name="logStatusFatal" description="Log messages with status fmi2Fatal"/>
    <Category name="logAll" description="Log all messages (debug)"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="1.0" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="pose[1]" valueReference="0" description="True platform pose (x)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="pose[2]" valueReference="1" description="True platform pose (y)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="pose[3]" valueReference="2" description="True platform pose (z)" causality="input" variability="continuous">
      <Real start="1.296" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="pose[4]" valueReference="3" description="True platform pose (phi)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="pose[5]" valueReference="4" description="True platform pose (theta)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="pose[6]" valueReference="5" description="True platform pose (psi)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="velocity[1]" valueReference="6" description="True pose rate (Euler-angle rates) (x)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="velocity[2]" valueReference="7" description="True pose rate (Euler-angle rates) (y)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="velocity[3]" valueReference="8" description="True pose rate (Euler-angle rates) (z)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="velocity[4]" valueReference="9" description="True pose rate (Euler-angle rates) (phi)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="velocity[5]" valueReference="10" description="True pose rate (Euler-angle rates) (theta)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="velocity[6]" valueReference="11" description="True pose rate (Euler-angle rates) (psi)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="winch_angle[1]" valueReference="12" description="True winch angle q (winch 1)" causality="input" variability="continuous">
      <Real start="468.520373353" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="winch_angle[2]" valueReference="13" description="True winch angle q (winch 2)" causality="input" variability="continuous">
      <Real start="441.589980205" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="winch_angle[3]" valueReference="14" description="True winch angle q (winch 3)" causality="input" variability="continuous">
      <Real start="460.010984303" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="winch_angle[4]" valueReference="15" description="True winch angle q (winch 4)" causality="input" variability="continuous">
      <Real start="450.447494371" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="winch_angle[5]" valueReference="16" description="True winch angle q (winch 5)" causality="input" variability="continuous">
      <Real start="468.520373353" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="winch_angle[6]" valueReference="17" description="True winch angle q (winch 6)" causality="input" variability="continuous">
      <Real start="441.589980205" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="winch_angle[7]" valueReference="18" description="True winch angle q (winch 7)" causality="input" variability="continuous">
      <Real start="460.010984303" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="winch_angle[8]" valueReference="19" description="True winch angle q (winch 8)" causality="input" variability="continuous">
      <Real start="450.447494371" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="winch_speed[1]" valueReference="20" description="True winch speed q_dot (winch 1)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="winch_speed[2]" valueReference="21" description="True winch speed q_dot (winch 2)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="winch_speed[3]" valueReference="22" description="True winch speed q_dot (winch 3)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="winch_speed[4]" valueReference="23" description="True winch speed q_dot (winch 4)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="winch_speed[5]" valueReference="24" description="True winch speed q_dot (winch 5)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="winch_speed[6]" valueReference="25" description="True winch speed q_dot (winch 6)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="winch_speed[7]" valueReference="26" description="True winch speed q_dot (winch 7)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="winch_speed[8]" valueReference="27" description="True winch speed q_dot (winch 8)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="counts_per_revolution" valueReference="28" description="Encoder counts per drum revolution; 0 = no quantisation" causality="parameter" variability="fixed">
      <Integer start="0"/>
    </ScalarVariable>
    <ScalarVariable name="quantisation" valueReference="29" description="Winch angle to a count: 0 = the count below (floor), 1 = the nearest count" causality="parameter" variability="fixed">
      <Integer start="0"/>
    </ScalarVariable>
    <ScalarVariable name="noise_seed" valueReference="30" description="Seed of the noise generator (SplitMix64, Box-Muller): same seed, same noise" causality="parameter" variability="fixed">
      <Integer start="0"/>
    </ScalarVariable>
    <ScalarVariable name="delay_steps" valueReference="31" description="Delay of every measurement in communication steps" causality="parameter" variability="fixed">
      <Integer start="0"/>
    </ScalarVariable>
    <ScalarVariable name="pose_noise[1]" valueReference="32" description="Standard deviation of the pose measurement noise (x)" causality="parameter" variability="fixed">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="pose_noise[2]" valueReference="33" description="Standard deviation of the pose measurement noise (y)" causality="parameter" variability="fixed">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="pose_noise[3]" valueReference="34" description="Standard deviation of the pose measurement noise (z)" causality="parameter" variability="fixed">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="pose_noise[4]" valueReference="35" description="Standard deviation of the pose measurement noise (phi)" causality="parameter" variability="fixed">
      <Real start="0.0" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="pose_noise[5]" valueReference="36" description="Standard deviation of the pose measurement noise (theta)" causality="parameter" variability="fixed">
      <Real start="0.0" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="pose_noise[6]" valueReference="37" description="Standard deviation of the pose measurement noise (psi)" causality="parameter" variability="fixed">
      <Real start="0.0" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="velocity_noise[1]" valueReference="38" description="Standard deviation of the pose-rate measurement noise (x)" causality="parameter" variability="fixed">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="velocity_noise[2]" valueReference="39" description="Standard deviation of the pose-rate measurement noise (y)" causality="parameter" variability="fixed">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="velocity_noise[3]" valueReference="40" description="Standard deviation of the pose-rate measurement noise (z)" causality="parameter" variability="fixed">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="velocity_noise[4]" valueReference="41" description="Standard deviation of the pose-rate measurement noise (phi)" causality="parameter" variability="fixed">
      <Real start="0.0" unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="velocity_noise[5]" valueReference="42" description="Standard deviation of the pose-rate measurement noise (theta)" causality="parameter" variability="fixed">
      <Real start="0.0" unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="velocity_noise[6]" valueReference="43" description="Standard deviation of the pose-rate measurement noise (psi)" causality="parameter" variability="fixed">
      <Real start="0.0" unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="winch_angle_noise[1]" valueReference="44" description="Standard deviation of the winch angle noise, before quantisation (winch 1)" causality="parameter" variability="fixed">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="winch_angle_noise[2]" valueReference="45" description="Standard deviation of the winch angle noise, before quantisation (winch 2)" causality="parameter" variability="fixed">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="winch_angle_noise[3]" valueReference="46" description="Standard deviation of the winch angle noise, before quantisation (winch 3)" causality="parameter" variability="fixed">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="winch_angle_noise[4]" valueReference="47" description="Standard deviation of the winch angle noise, before quantisation (winch 4)" causality="parameter" variability="fixed">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="winch_angle_noise[5]" valueReference="48" description="Standard deviation of the winch angle noise, before quantisation (winch 5)" causality="parameter" variability="fixed">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="winch_angle_noise[6]" valueReference="49" description="Standard deviation of the winch angle noise, before quantisation (winch 6)" causality="parameter" variability="fixed">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="winch_angle_noise[7]" valueReference="50" description="Standard deviation of the winch angle noise, before quantisation (winch 7)" causality="parameter" variability="fixed">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="winch_angle_noise[8]" valueReference="51" description="Standard deviation of the winch angle noise, before quantisation (winch 8)" causality="parameter" variability="fixed">
      <Real start="0.0" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="winch_speed_noise[1]" valueReference="52" description="Standard deviation of the winch speed noise (winch 1)" causality="parameter" variability="fixed">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="winch_speed_noise[2]" valueReference="53" description="Standard deviation of the winch speed noise (winch 2)" causality="parameter" variability="fixed">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="winch_speed_noise[3]" valueReference="54" description="Standard deviation of the winch speed noise (winch 3)" causality="parameter" variability="fixed">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="winch_speed_noise[4]" valueReference="55" description="Standard deviation of the winch speed noise (winch 4)" causality="parameter" variability="fixed">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="winch_speed_noise[5]" valueReference="56" description="Standard deviation of the winch speed noise (winch 5)" causality="parameter" variability="fixed">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="winch_speed_noise[6]" valueReference="57" description="Standard deviation of the winch speed noise (winch 6)" causality="parameter" variability="fixed">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="winch_speed_noise[7]" valueReference="58" description="Standard deviation of the winch speed noise (winch 7)" causality="parameter" variability="fixed">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="winch_speed_noise[8]" valueReference="59" description="Standard deviation of the winch speed noise (winch 8)" causality="parameter" variability="fixed">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="measured_pose[1]" valueReference="60" description="Measured platform pose (x)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="measured_pose[2]" valueReference="61" description="Measured platform pose (y)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="measured_pose[3]" valueReference="62" description="Measured platform pose (z)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="measured_pose[4]" valueReference="63" description="Measured platform pose (phi)" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="measured_pose[5]" valueReference="64" description="Measured platform pose (theta)" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="measured_pose[6]" valueReference="65" description="Measured platform pose (psi)" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="measured_velocity[1]" valueReference="66" description="Measured pose rate (x)" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="measured_velocity[2]" valueReference="67" description="Measured pose rate (y)" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="measured_velocity[3]" valueReference="68" description="Measured pose rate (z)" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="measured_velocity[4]" valueReference="69" description="Measured pose rate (phi)" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="measured_velocity[5]" valueReference="70" description="Measured pose rate (theta)" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="measured_velocity[6]" valueReference="71" description="Measured pose rate (psi)" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="measured_winch_angle[1]" valueReference="72" description="Measured winch angle (winch 1)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="measured_winch_angle[2]" valueReference="73" description="Measured winch angle (winch 2)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="measured_winch_angle[3]" valueReference="74" description="Measured winch angle (winch 3)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="measured_winch_angle[4]" valueReference="75" description="Measured winch angle (winch 4)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="measured_winch_angle[5]" valueReference="76" description="Measured winch angle (winch 5)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="measured_winch_angle[6]" valueReference="77" description="Measured winch angle (winch 6)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="measured_winch_angle[7]" valueReference="78" description="Measured winch angle (winch 7)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="measured_winch_angle[8]" valueReference="79" description="Measured winch angle (winch 8)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="measured_winch_speed[1]" valueReference="80" description="Measured winch speed (winch 1)" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="measured_winch_speed[2]" valueReference="81" description="Measured winch speed (winch 2)" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="measured_winch_speed[3]" valueReference="82" description="Measured winch speed (winch 3)" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="measured_winch_speed[4]" valueReference="83" description="Measured winch speed (winch 4)" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="measured_winch_speed[5]" valueReference="84" description="Measured winch speed (winch 5)" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="measured_winch_speed[6]" valueReference="85" description="Measured winch speed (winch 6)" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="measured_winch_speed[7]" valueReference="86" description="Measured winch speed (winch 7)" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="measured_winch_speed[8]" valueReference="87" description="Measured winch speed (winch 8)" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="61" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="62" dependencies="2" dependenciesKind="dependent"/>
      <Unknown index="63" dependencies="3" dependenciesKind="dependent"/>
      <Unknown index="64" dependencies="4" dependenciesKind="dependent"/>
      <Unknown index="65" dependencies="5" dependenciesKind="dependent"/>
      <Unknown index="66" dependencies="6" dependenciesKind="dependent"/>
      <Unknown index="67" dependencies="7" dependenciesKind="dependent"/>
      <Unknown index="68" dependencies="8" dependenciesKind="dependent"/>
      <Unknown index="69" dependencies="9" dependenciesKind="dependent"/>
      <Unknown index="70" dependencies="10" dependenciesKind="dependent"/>
      <Unknown index="71" dependencies="11" dependenciesKind="dependent"/>
      <Unknown index="72" dependencies="12" dependenciesKind="dependent"/>
      <Unknown index="73" dependencies="13" dependenciesKind="dependent"/>
      <Unknown index="74" dependencies="14" dependenciesKind="dependent"/>
      <Unknown index="75" dependencies="15" dependenciesKind="dependent"/>
      <Unknown index="76" dependencies="16" dependenciesKind="dependent"/>
      <Unknown index="77" dependencies="17" dependenciesKind="dependent"/>
      <Unknown index="78" dependencies="18" dependenciesKind="dependent"/>
      <Unknown index="79" dependencies="19" dependenciesKind="dependent"/>
      <Unknown index="80" dependencies="20" dependenciesKind="dependent"/>
      <Unknown index="81" dependencies="21" dependenciesKind="dependent"/>
      <Unknown index="82" dependencies="22" dependenciesKind="dependent"/>
      <Unknown index="83" dependencies="23" dependenciesKind="dependent"/>
      <Unknown index="84" dependencies="24" dependenciesKind="dependent"/>
      <Unknown index="85" dependencies="25" dependenciesKind="dependent"/>
      <Unknown index="86" dependencies="26" dependenciesKind="dependent"/>
      <Unknown index="87" dependencies="27" dependenciesKind="dependent"/>
      <Unknown index="88" dependencies="28" dependenciesKind="dependent"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="61" dependencies="1 31 32 33" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="62" dependencies="2 31 32 34" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="63" dependencies="3 31 32 35" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="64" dependencies="4 31 32 36" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="65" dependencies="5 31 32 37" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="66" dependencies="6 31 32 38" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="67" dependencies="7 31 32 39" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="68" dependencies="8 31 32 40" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="69" dependencies="9 31 32 41" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="70" dependencies="10 31 32 42" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="71" dependencies="11 31 32 43" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="72" dependencies="12 31 32 44" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="73" dependencies="13 29 30 31 32 45" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="74" dependencies="14 29 30 31 32 46" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="75" dependencies="15 29 30 31 32 47" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="76" dependencies="16 29 30 31 32 48" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="77" dependencies="17 29 30 31 32 49" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="78" dependencies="18 29 30 31 32 50" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="79" dependencies="19 29 30 31 32 51" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="80" dependencies="20 29 30 31 32 52" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="81" dependencies="21 31 32 53" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="82" dependencies="22 31 32 54" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="83" dependencies="23 31 32 55" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="84" dependencies="24 31 32 56" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="85" dependencies="25 31 32 57" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="86" dependencies="26 31 32 58" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="87" dependencies="27 31 32 59" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="88" dependencies="28 31 32 60" dependenciesKind="dependent dependent dependent dependent"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
