<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="CoGiRo cable-driven parallel robot (plant)" guid="{b7d1fd4b-1b38-9383-c5d1-0d65465a4056}" description="CoGiRo: 8 rigid cables, winches with inertia, viscous and Coulomb friction, a 6-DOF platform and a payload (El-Ghazaly, Gouttefarde, Creuze 2014)" author="cogiro-fmi contributors" version="0.1.0" license="MIT OR Apache-2.0" generationTool="fmi2-export (cogiro-fmi 0.1.0)" generationDateAndTime="2026-12-14T00:00:00Z" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="cogiro_plant" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
  <DefaultExperiment startTime="0.0" stopTime="108.30885286770429" tolerance="1e-6" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="torque[1]" valueReference="0" description="Motor torque, positive when winding the cable in (at rest without friction torque = r tension)" causality="input" variability="continuous">
      <Real start="6.597694" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="torque[2]" valueReference="1" description="Motor torque, positive when winding the cable in (at rest without friction torque = r tension)" causality="input" variability="continuous">
      <Real start="4.654708" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="torque[3]" valueReference="2" description="Motor torque, positive when winding the cable in (at rest without friction torque = r tension)" causality="input" variability="continuous">
      <Real start="4.793313" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="torque[4]" valueReference="3" description="Motor torque, positive when winding the cable in (at rest without friction torque = r tension)" causality="input" variability="continuous">
      <Real start="5.09173" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="torque[5]" valueReference="4" description="Motor torque, positive when winding the cable in (at rest without friction torque = r tension)" causality="input" variability="continuous">
      <Real start="4.881981" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="torque[6]" valueReference="5" description="Motor torque, positive when winding the cable in (at rest without friction torque = r tension)" causality="input" variability="continuous">
      <Real start="6.304691" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="torque[7]" valueReference="6" description="Motor torque, positive when winding the cable in (at rest without friction torque = r tension)" causality="input" variability="continuous">
      <Real start="5.400792" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="torque[8]" valueReference="7" description="Motor torque, positive when winding the cable in (at rest without friction torque = r tension)" causality="input" variability="continuous">
      <Real start="4.748073" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wrench_disturbance[1]" valueReference="8" description="External wrench F_d on the platform: force in the base frame, moment about the platform origin (x)" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wrench_disturbance[2]" valueReference="9" description="External wrench F_d on the platform: force in the base frame, moment about the platform origin (y)" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wrench_disturbance[3]" valueReference="10" description="External wrench F_d on the platform: force in the base frame, moment about the platform origin (z)" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wrench_disturbance[4]" valueReference="11" description="External wrench F_d on the platform: force in the base frame, moment about the platform origin (phi)" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wrench_disturbance[5]" valueReference="12" description="External wrench F_d on the platform: force in the base frame, moment about the platform origin (theta)" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wrench_disturbance[6]" valueReference="13" description="External wrench F_d on the platform: force in the base frame, moment about the platform origin (psi)" causality="input" variability="continuous">
      <Real start="0.0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="chi_p[1]" valueReference="14" description="True platform inertial parameters without payload, eq. (13) order (Table 2, chi_PNL) (XX)" causality="parameter" variability="fixed">
      <Real start="62.0" unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="chi_p[2]" valueReference="15" description="True platform inertial parameters without payload, eq. (13) order (Table 2, chi_PNL) (XY)" causality="parameter" variability="fixed">
      <Real start="-0.32" unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="chi_p[3]" valueReference="16" description="True platform inertial parameters without payload, eq. (13) order (Table 2, chi_PNL) (XZ)" causality="parameter" variability="fixed">
      <Real start="-0.02" unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="chi_p[4]" valueReference="17" description="True platform inertial parameters without payload, eq. (13) order (Table 2, chi_PNL) (YY)" causality="parameter" variability="fixed">
      <Real start="60.0" unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="chi_p[5]" valueReference="18" description="True platform inertial parameters without payload, eq. (13) order (Table 2, chi_PNL) (YZ)" causality="parameter" variability="fixed">
      <Real start="4.5" unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="chi_p[6]" valueReference="19" description="True platform inertial parameters without payload, eq. (13) order (Table 2, chi_PNL) (ZZ)" causality="parameter" variability="fixed">
      <Real start="22.0" unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="chi_p[7]" valueReference="20" description="True platform inertial parameters without payload, eq. (13) order (Table 2, chi_PNL) (MX)" causality="parameter" variability="fixed">
      <Real start="0.0" unit="kg.m"/>
    </ScalarVariable>
    <ScalarVariable name="chi_p[8]" valueReference="21" description="True platform inertial parameters without payload, eq. (13) order (Table 2, chi_PNL) (MY)" causality="parameter" variability="fixed">
      <Real start="-7.5" unit="kg.m"/>
    </ScalarVariable>
    <ScalarVariable name="chi_p[9]" valueReference="22" description="True platform inertial parameters without payload, eq. (13) order (Table 2, chi_PNL) (MZ)" causality="parameter" variability="fixed">
      <Real start="0.0" unit="kg.m"/>
    </ScalarVariable>
    <ScalarVariable name="chi_p[10]" valueReference="23" description="True platform inertial parameters without payload, eq. (13) order (Table 2, chi_PNL) (M)" causality="parameter" variability="fixed">
      <Real start="79.0" unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="payload_chi_p[1]" valueReference="24" description="Platform with its payload, replacing chi_p while the payload is attached (Table 2, chi_PL) (XX)" causality="parameter" variability="fixed">
      <Real start="132.0" unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="payload_chi_p[2]" valueReference="25" description="Platform with its payload, replacing chi_p while the payload is attached (Table 2, chi_PL) (XY)" causality="parameter" variability="fixed">
      <Real start="0.0" unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="payload_chi_p[3]" valueReference="26" description="Platform with its payload, replacing chi_p while the payload is attached (Table 2, chi_PL) (XZ)" causality="parameter" variability="fixed">
      <Real start="-3.0" unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="payload_chi_p[4]" valueReference="27" description="Platform with its payload, replacing chi_p while the payload is attached (Table 2, chi_PL) (YY)" causality="parameter" variability="fixed">
      <Real start="135.0" unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="payload_chi_p[5]" valueReference="28" description="Platform with its payload, replacing chi_p while the payload is attached (Table 2, chi_PL) (YZ)" causality="parameter" variability="fixed">
      <Real start="-2.0" unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="payload_chi_p[6]" valueReference="29" description="Platform with its payload, replacing chi_p while the payload is attached (Table 2, chi_PL) (ZZ)" causality="parameter" variability="fixed">
      <Real start="45.0" unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="payload_chi_p[7]" valueReference="30" description="Platform with its payload, replacing chi_p while the payload is attached (Table 2, chi_PL) (MX)" causality="parameter" variability="fixed">
      <Real start="-28.0" unit="kg.m"/>
    </ScalarVariable>
    <ScalarVariable name="payload_chi_p[8]" valueReference="31" description="Platform with its payload, replacing chi_p while the payload is attached (Table 2, chi_PL) (MY)" causality="parameter" variability="fixed">
      <Real start="-7.5" unit="kg.m"/>
    </ScalarVariable>
    <ScalarVariable name="payload_chi_p[9]" valueReference="32" description="Platform with its payload, replacing chi_p while the payload is attached (Table 2, chi_PL) (MZ)" causality="parameter" variability="fixed">
      <Real start="0.0" unit="kg.m"/>
    </ScalarVariable>
    <ScalarVariable name="payload_chi_p[10]" valueReference="33" description="Platform with its payload, replacing chi_p while the payload is attached (Table 2, chi_PL) (M)" causality="parameter" variability="fixed">
      <Real start="200.0" unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="payload_enabled" valueReference="34" description="Attach the payload at payload_attach_time and release it at payload_release_time (Case B); false for Case A" causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="payload_attach_time" valueReference="35" description="Instant the payload is attached (default: the trajectory reaches x3)" causality="parameter" variability="fixed">
      <Real start="30.06385992984294" unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="payload_release_time" valueReference="36" description="Instant the payload is released (default: the trajectory reaches x6)" causality="parameter" variability="fixed">
      <Real start="62.485981058905864" unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="Ia[1]" valueReference="37" description="Winch inertia (Table 3)" causality="parameter" variability="fixed">
      <Real start="0.0311" unit="kg.m2" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Ia[2]" valueReference="38" description="Winch inertia (Table 3)" causality="parameter" variability="fixed">
      <Real start="0.0311" unit="kg.m2" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Ia[3]" valueReference="39" description="Winch inertia (Table 3)" causality="parameter" variability="fixed">
      <Real start="0.0311" unit="kg.m2" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Ia[4]" valueReference="40" description="Winch inertia (Table 3)" causality="parameter" variability="fixed">
      <Real start="0.0311" unit="kg.m2" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Ia[5]" valueReference="41" description="Winch inertia (Table 3)" causality="parameter" variability="fixed">
      <Real start="0.0311" unit="kg.m2" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Ia[6]" valueReference="42" description="Winch inertia (Table 3)" causality="parameter" variability="fixed">
      <Real start="0.0311" unit="kg.m2" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Ia[7]" valueReference="43" description="Winch inertia (Table 3)" causality="parameter" variability="fixed">
      <Real start="0.0311" unit="kg.m2" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Ia[8]" valueReference="44" description="Winch inertia (Table 3)" causality="parameter" variability="fixed">
      <Real start="0.0311" unit="kg.m2" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Fv[1]" valueReference="45" description="Winch viscous friction (Table 3)" causality="parameter" variability="fixed">
      <Real start="0.02" unit="N.m.s/rad" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Fv[2]" valueReference="46" description="Winch viscous friction (Table 3)" causality="parameter" variability="fixed">
      <Real start="0.02" unit="N.m.s/rad" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Fv[3]" valueReference="47" description="Winch viscous friction (Table 3)" causality="parameter" variability="fixed">
      <Real start="0.02" unit="N.m.s/rad" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Fv[4]" valueReference="48" description="Winch viscous friction (Table 3)" causality="parameter" variability="fixed">
      <Real start="0.02" unit="N.m.s/rad" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Fv[5]" valueReference="49" description="Winch viscous friction (Table 3)" causality="parameter" variability="fixed">
      <Real start="0.02" unit="N.m.s/rad" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Fv[6]" valueReference="50" description="Winch viscous friction (Table 3)" causality="parameter" variability="fixed">
      <Real start="0.02" unit="N.m.s/rad" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Fv[7]" valueReference="51" description="Winch viscous friction (Table 3)" causality="parameter" variability="fixed">
      <Real start="0.02" unit="N.m.s/rad" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Fv[8]" valueReference="52" description="Winch viscous friction (Table 3)" causality="parameter" variability="fixed">
      <Real start="0.02" unit="N.m.s/rad" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Fc[1]" valueReference="53" description="Winch Coulomb friction torque (Table 3)" causality="parameter" variability="fixed">
      <Real start="3.0" unit="N.m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Fc[2]" valueReference="54" description="Winch Coulomb friction torque (Table 3)" causality="parameter" variability="fixed">
      <Real start="3.0" unit="N.m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Fc[3]" valueReference="55" description="Winch Coulomb friction torque (Table 3)" causality="parameter" variability="fixed">
      <Real start="3.0" unit="N.m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Fc[4]" valueReference="56" description="Winch Coulomb friction torque (Table 3)" causality="parameter" variability="fixed">
      <Real start="3.0" unit="N.m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Fc[5]" valueReference="57" description="Winch Coulomb friction torque (Table 3)" causality="parameter" variability="fixed">
      <Real start="3.0" unit="N.m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Fc[6]" valueReference="58" description="Winch Coulomb friction torque (Table 3)" causality="parameter" variability="fixed">
      <Real start="3.0" unit="N.m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Fc[7]" valueReference="59" description="Winch Coulomb friction torque (Table 3)" causality="parameter" variability="fixed">
      <Real start="3.0" unit="N.m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Fc[8]" valueReference="60" description="Winch Coulomb friction torque (Table 3)" causality="parameter" variability="fixed">
      <Real start="3.0" unit="N.m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="base_point[1,1]" valueReference="61" description="Cable exit point A_i on the frame, base frame (Table 1)" causality="parameter" variability="fixed">
      <Real start="-7.5" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="base_point[1,2]" valueReference="62" description="Cable exit point A_i on the frame, base frame (Table 1)" causality="parameter" variability="fixed">
      <Real start="-5.5" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="base_point[1,3]" valueReference="63" description="Cable exit point A_i on the frame, base frame (Table 1)" causality="parameter" variability="fixed">
      <Real start="6.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="base_point[2,1]" valueReference="64" description="Cable exit point A_i on the frame, base frame (Table 1)" causality="parameter" variability="fixed">
      <Real start="-7.5" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="base_point[2,2]" valueReference="65" description="Cable exit point A_i on the frame, base frame (Table 1)" causality="parameter" variability="fixed">
      <Real start="-5.5" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="base_point[2,3]" valueReference="66" description="Cable exit point A_i on the frame, base frame (Table 1)" causality="parameter" variability="fixed">
      <Real start="6.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="base_point[3,1]" valueReference="67" description="Cable exit point A_i on the frame, base frame (Table 1)" causality="parameter" variability="fixed">
      <Real start="-7.5" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="base_point[3,2]" valueReference="68" description="Cable exit point A_i on the frame, base frame (Table 1)" causality="parameter" variability="fixed">
      <Real start="5.5" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="base_point[3,3]" valueReference="69" description="Cable exit point A_i on the frame, base frame (Table 1)" causality="parameter" variability="fixed">
      <Real start="6.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="base_point[4,1]" valueReference="70" description="Cable exit point A_i on the frame, base frame (Table 1)" causality="parameter" variability="fixed">
      <Real start="-7.5" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="base_point[4,2]" valueReference="71" description="Cable exit point A_i on the frame, base frame (Table 1)" causality="parameter" variability="fixed">
      <Real start="5.5" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="base_point[4,3]" valueReference="72" description="Cable exit point A_i on the frame, base frame (Table 1)" causality="parameter" variability="fixed">
      <Real start="6.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="base_point[5,1]" valueReference="73" description="Cable exit point A_i on the frame, base frame (Table 1)" causality="parameter" variability="fixed">
      <Real start="7.5" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="base_point[5,2]" valueReference="74" description="Cable exit point A_i on the frame, base frame (Table 1)" causality="parameter" variability="fixed">
      <Real start="5.5" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="base_point[5,3]" valueReference="75" description="Cable exit point A_i on the frame, base frame (Table 1)" causality="parameter" variability="fixed">
      <Real start="6.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="base_point[6,1]" valueReference="76" description="Cable exit point A_i on the frame, base frame (Table 1)" causality="parameter" variability="fixed">
      <Real start="7.5" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="base_point[6,2]" valueReference="77" description="Cable exit point A_i on the frame, base frame (Table 1)" causality="parameter" variability="fixed">
      <Real start="5.5" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="base_point[6,3]" valueReference="78" description="Cable exit point A_i on the frame, base frame (Table 1)" causality="parameter" variability="fixed">
      <Real start="6.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="base_point[7,1]" valueReference="79" description="Cable exit point A_i on the frame, base frame (Table 1)" causality="parameter" variability="fixed">
      <Real start="7.5" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="base_point[7,2]" valueReference="80" description="Cable exit point A_i on the frame, base frame (Table 1)" causality="parameter" variability="fixed">
      <Real start="-5.5" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="base_point[7,3]" valueReference="81" description="Cable exit point A_i on the frame, base frame (Table 1)" causality="parameter" variability="fixed">
      <Real start="6.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="base_point[8,1]" valueReference="82" description="Cable exit point A_i on the frame, base frame (Table 1)" causality="parameter" variability="fixed">
      <Real start="7.5" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="base_point[8,2]" valueReference="83" description="Cable exit point A_i on the frame, base frame (Table 1)" causality="parameter" variability="fixed">
      <Real start="-5.5" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="base_point[8,3]" valueReference="84" description="Cable exit point A_i on the frame, base frame (Table 1)" causality="parameter" variability="fixed">
      <Real start="6.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="platform_point[1,1]" valueReference="85" description="Cable attach point B_i on the platform, platform frame (Table 1)" causality="parameter" variability="fixed">
      <Real start="0.5" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="platform_point[1,2]" valueReference="86" description="Cable attach point B_i on the platform, platform frame (Table 1)" causality="parameter" variability="fixed">
      <Real start="-0.5" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="platform_point[1,3]" valueReference="87" description="Cable attach point B_i on the platform, platform frame (Table 1)" causality="parameter" variability="fixed">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="platform_point[2,1]" valueReference="88" description="Cable attach point B_i on the platform, platform frame (Table 1)" causality="parameter" variability="fixed">
      <Real start="-0.5" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="platform_point[2,2]" valueReference="89" description="Cable attach point B_i on the platform, platform frame (Table 1)" causality="parameter" variability="fixed">
      <Real start="0.5" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="platform_point[2,3]" valueReference="90" description="Cable attach point B_i on the platform, platform frame (Table 1)" causality="parameter" variability="fixed">
      <Real start="1.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="platform_point[3,1]" valueReference="91" description="Cable attach point B_i on the platform, platform frame (Table 1)" causality="parameter" variability="fixed">
      <Real start="-0.5" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="platform_point[3,2]" valueReference="92" description="Cable attach point B_i on the platform, platform frame (Table 1)" causality="parameter" variability="fixed">
      <Real start="-0.5" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="platform_point[3,3]" valueReference="93" description="Cable attach point B_i on the platform, platform frame (Table 1)" causality="parameter" variability="fixed">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="platform_point[4,1]" valueReference="94" description="Cable attach point B_i on the platform, platform frame (Table 1)" causality="parameter" variability="fixed">
      <Real start="0.5" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="platform_point[4,2]" valueReference="95" description="Cable attach point B_i on the platform, platform frame (Table 1)" causality="parameter" variability="fixed">
      <Real start="0.5" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="platform_point[4,3]" valueReference="96" description="Cable attach point B_i on the platform, platform frame (Table 1)" causality="parameter" variability="fixed">
      <Real start="1.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="platform_point[5,1]" valueReference="97" description="Cable attach point B_i on the platform, platform frame (Table 1)" causality="parameter" variability="fixed">
      <Real start="-0.5" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="platform_point[5,2]" valueReference="98" description="Cable attach point B_i on the platform, platform frame (Table 1)" causality="parameter" variability="fixed">
      <Real start="0.5" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="platform_point[5,3]" valueReference="99" description="Cable attach point B_i on the platform, platform frame (Table 1)" causality="parameter" variability="fixed">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="platform_point[6,1]" valueReference="100" description="Cable attach point B_i on the platform, platform frame (Table 1)" causality="parameter" variability="fixed">
      <Real start="0.5" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="platform_point[6,2]" valueReference="101" description="Cable attach point B_i on the platform, platform frame (Table 1)" causality="parameter" variability="fixed">
      <Real start="-0.5" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="platform_point[6,3]" valueReference="102" description="Cable attach point B_i on the platform, platform frame (Table 1)" causality="parameter" variability="fixed">
      <Real start="1.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="platform_point[7,1]" valueReference="103" description="Cable attach point B_i on the platform, platform frame (Table 1)" causality="parameter" variability="fixed">
      <Real start="0.5" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="platform_point[7,2]" valueReference="104" description="Cable attach point B_i on the platform, platform frame (Table 1)" causality="parameter" variability="fixed">
      <Real start="0.5" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="platform_point[7,3]" valueReference="105" description="Cable attach point B_i on the platform, platform frame (Table 1)" causality="parameter" variability="fixed">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="platform_point[8,1]" valueReference="106" description="Cable attach point B_i on the platform, platform frame (Table 1)" causality="parameter" variability="fixed">
      <Real start="-0.5" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="platform_point[8,2]" valueReference="107" description="Cable attach point B_i on the platform, platform frame (Table 1)" causality="parameter" variability="fixed">
      <Real start="-0.5" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="platform_point[8,3]" valueReference="108" description="Cable attach point B_i on the platform, platform frame (Table 1)" causality="parameter" variability="fixed">
      <Real start="1.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="r[1]" valueReference="109" description="Winch transmission ratio r = cable length / winch angle (Table 3)" causality="parameter" variability="fixed">
      <Real start="0.0225" unit="m/rad" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="r[2]" valueReference="110" description="Winch transmission ratio r = cable length / winch angle (Table 3)" causality="parameter" variability="fixed">
      <Real start="0.0225" unit="m/rad" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="r[3]" valueReference="111" description="Winch transmission ratio r = cable length / winch angle (Table 3)" causality="parameter" variability="fixed">
      <Real start="0.0225" unit="m/rad" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="r[4]" valueReference="112" description="Winch transmission ratio r = cable length / winch angle (Table 3)" causality="parameter" variability="fixed">
      <Real start="0.0225" unit="m/rad" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="r[5]" valueReference="113" description="Winch transmission ratio r = cable length / winch angle (Table 3)" causality="parameter" variability="fixed">
      <Real start="0.0225" unit="m/rad" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="r[6]" valueReference="114" description="Winch transmission ratio r = cable length / winch angle (Table 3)" causality="parameter" variability="fixed">
      <Real start="0.0225" unit="m/rad" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="r[7]" valueReference="115" description="Winch transmission ratio r = cable length / winch angle (Table 3)" causality="parameter" variability="fixed">
      <Real start="0.0225" unit="m/rad" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="r[8]" valueReference="116" description="Winch transmission ratio r = cable length / winch angle (Table 3)" causality="parameter" variability="fixed">
      <Real start="0.0225" unit="m/rad" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="g" valueReference="117" description="Gravity acceleration, acting along -z" causality="parameter" variability="fixed">
      <Real start="9.81" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="friction_speed" valueReference="118" description="Coulomb friction regularisation: sign(q_dot) is replaced by tanh(q_dot / friction_speed)" causality="parameter" variability="fixed">
      <Real start="0.05" unit="rad/s" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tolerance" valueReference="119" description="Relative error tolerance of the plant's error-controlled integrators (solver = 1 or 3)" causality="parameter" variability="fixed">
      <Real start="1e-6" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="absolute_tolerance" valueReference="120" description="Absolute error tolerance of the integrator, on pose [m, rad] and rates [m/s, rad/s]" causality="parameter" variability="fixed">
      <Real start="1e-6" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="pose_start[1]" valueReference="121" description="Initial pose (x)" causality="parameter" variability="fixed">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="pose_start[2]" valueReference="122" description="Initial pose (y)" causality="parameter" variability="fixed">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="pose_start[3]" valueReference="123" description="Initial pose (z)" causality="parameter" variability="fixed">
      <Real start="1.296" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="pose_start[4]" valueReference="124" description="Initial pose (phi)" causality="parameter" variability="fixed">
      <Real start="0.0" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="pose_start[5]" valueReference="125" description="Initial pose (theta)" causality="parameter" variability="fixed">
      <Real start="0.0" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="pose_start[6]" valueReference="126" description="Initial pose (psi)" causality="parameter" variability="fixed">
      <Real start="0.0" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="velocity_start[1]" valueReference="127" description="Initial pose rate (x)" causality="parameter" variability="fixed">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="velocity_start[2]" valueReference="128" description="Initial pose rate (y)" causality="parameter" variability="fixed">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="velocity_start[3]" valueReference="129" description="Initial pose rate (z)" causality="parameter" variability="fixed">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="velocity_start[4]" valueReference="130" description="Initial pose rate (phi)" causality="parameter" variability="fixed">
      <Real start="0.0" unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="velocity_start[5]" valueReference="131" description="Initial pose rate (theta)" causality="parameter" variability="fixed">
      <Real start="0.0" unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="velocity_start[6]" valueReference="132" description="Initial pose rate (psi)" causality="parameter" variability="fixed">
      <Real start="0.0" unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="pose[1]" valueReference="133" description="Platform pose (x)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="pose[2]" valueReference="134" description="Platform pose (y)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="pose[3]" valueReference="135" description="Platform pose (z)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="pose[4]" valueReference="136" description="Platform pose (phi)" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="pose[5]" valueReference="137" description="Platform pose (theta)" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="pose[6]" valueReference="138" description="Platform pose (psi)" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="velocity[1]" valueReference="139" description="Pose rate (Euler-angle rates, not the angular velocity) (x)" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="velocity[2]" valueReference="140" description="Pose rate (Euler-angle rates, not the angular velocity) (y)" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="velocity[3]" valueReference="141" description="Pose rate (Euler-angle rates, not the angular velocity) (z)" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="velocity[4]" valueReference="142" description="Pose rate (Euler-angle rates, not the angular velocity) (phi)" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="velocity[5]" valueReference="143" description="Pose rate (Euler-angle rates, not the angular velocity) (theta)" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="velocity[6]" valueReference="144" description="Pose rate (Euler-angle rates, not the angular velocity) (psi)" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="acceleration[1]" valueReference="145" description="Pose acceleration (x)" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="acceleration[2]" valueReference="146" description="Pose acceleration (y)" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="acceleration[3]" valueReference="147" description="Pose acceleration (z)" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="acceleration[4]" valueReference="148" description="Pose acceleration (phi)" causality="output" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="acceleration[5]" valueReference="149" description="Pose acceleration (theta)" causality="output" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="acceleration[6]" valueReference="150" description="Pose acceleration (psi)" causality="output" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="tension[1]" valueReference="151" description="Cable tension at the platform (rigid cables: negative when the model would need the cable to push, see slack_cables; elastic cables: never negative)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tension[2]" valueReference="152" description="Cable tension at the platform (rigid cables: negative when the model would need the cable to push, see slack_cables; elastic cables: never negative)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tension[3]" valueReference="153" description="Cable tension at the platform (rigid cables: negative when the model would need the cable to push, see slack_cables; elastic cables: never negative)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tension[4]" valueReference="154" description="Cable tension at the platform (rigid cables: negative when the model would need the cable to push, see slack_cables; elastic cables: never negative)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tension[5]" valueReference="155" description="Cable tension at the platform (rigid cables: negative when the model would need the cable to push, see slack_cables; elastic cables: never negative)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tension[6]" valueReference="156" description="Cable tension at the platform (rigid cables: negative when the model would need the cable to push, see slack_cables; elastic cables: never negative)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tension[7]" valueReference="157" description="Cable tension at the platform (rigid cables: negative when the model would need the cable to push, see slack_cables; elastic cables: never negative)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tension[8]" valueReference="158" description="Cable tension at the platform (rigid cables: negative when the model would need the cable to push, see slack_cables; elastic cables: never negative)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="cable_length[1]" valueReference="159" description="Cable length from exit point to platform" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="cable_length[2]" valueReference="160" description="Cable length from exit point to platform" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="cable_length[3]" valueReference="161" description="Cable length from exit point to platform" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="cable_length[4]" valueReference="162" description="Cable length from exit point to platform" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="cable_length[5]" valueReference="163" description="Cable length from exit point to platform" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="cable_length[6]" valueReference="164" description="Cable length from exit point to platform" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="cable_length[7]" valueReference="165" description="Cable length from exit point to platform" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="cable_length[8]" valueReference="166" description="Cable length from exit point to platform" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="cable_speed[1]" valueReference="167" description="Cable length rate (positive when paying out)" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="cable_speed[2]" valueReference="168" description="Cable length rate (positive when paying out)" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="cable_speed[3]" valueReference="169" description="Cable length rate (positive when paying out)" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="cable_speed[4]" valueReference="170" description="Cable length rate (positive when paying out)" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="cable_speed[5]" valueReference="171" description="Cable length rate (positive when paying out)" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="cable_speed[6]" valueReference="172" description="Cable length rate (positive when paying out)" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="cable_speed[7]" valueReference="173" description="Cable length rate (positive when paying out)" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="cable_speed[8]" valueReference="174" description="Cable length rate (positive when paying out)" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="winch_angle[1]" valueReference="175" description="Winch angle q, r q = unstretched cable length (= cable_length with rigid cables)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="winch_angle[2]" valueReference="176" description="Winch angle q, r q = unstretched cable length (= cable_length with rigid cables)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="winch_angle[3]" valueReference="177" description="Winch angle q, r q = unstretched cable length (= cable_length with rigid cables)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="winch_angle[4]" valueReference="178" description="Winch angle q, r q = unstretched cable length (= cable_length with rigid cables)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="winch_angle[5]" valueReference="179" description="Winch angle q, r q = unstretched cable length (= cable_length with rigid cables)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="winch_angle[6]" valueReference="180" description="Winch angle q, r q = unstretched cable length (= cable_length with rigid cables)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="winch_angle[7]" valueReference="181" description="Winch angle q, r q = unstretched cable length (= cable_length with rigid cables)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="winch_angle[8]" valueReference="182" description="Winch angle q, r q = unstretched cable length (= cable_length with rigid cables)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="winch_speed[1]" valueReference="183" description="Winch speed" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="winch_speed[2]" valueReference="184" description="Winch speed" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="winch_speed[3]" valueReference="185" description="Winch speed" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="winch_speed[4]" valueReference="186" description="Winch speed" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="winch_speed[5]" valueReference="187" description="Winch speed" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="winch_speed[6]" valueReference="188" description="Winch speed" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="winch_speed[7]" valueReference="189" description="Winch speed" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="winch_speed[8]" valueReference="190" description="Winch speed" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="slack_cables" valueReference="191" description="Number of slack cables: rigid cables whose tension is negative (they would go slack); elastic cables whose spring would push (they carry nothing)" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="payload_attached" valueReference="192" description="Whether the payload is on the platform" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="solver" valueReference="193" description="Integrator: 1 = Dormand-Prince 5(4) with error control (tolerance, absolute_tolerance); 2 = Kutta's 3rd-order Runge-Kutta in fixed substeps of at most max_step (no error control); 3 = Kutta's 3rd-order Runge-Kutta with error control (tolerance, absolute_tolerance), the midpoint solution as estimate (default)" causality="parameter" variability="fixed">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="max_step" valueReference="194" description="Largest substep of the fixed-step integrator (solver = 2): from 1e-6 s up to its stability limit, about 1.3 ms for Table 3's winches" causality="parameter" variability="fixed">
      <Real start="0.001" unit="s" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="integrator_steps" valueReference="195" description="Substeps the integrator accepted since initialization (saturates at 2^31 - 1)" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="integrator_rejected_steps" valueReference="196" description="Substeps the error control rejected and retried shorter since initialization (solver = 1 or 3)" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="cable_model" valueReference="197" description="Cable model: 0 = rigid massless cables, the winch angles follow the pose (the paper's model, default); 1 = elastic cables, each an axial Kelvin-Voigt spring (EA, cable_damping) between its winch and the platform, the winch angles states of their own with r q = unstretched length; pre-stretched at the start so that pose_start with the holding torques is an equilibrium; 2 = sagging cables, the elastic cables' winches with each cable a quasi-static elastic catenary of linear mass cable_linear_mass, started in equilibrium at pose_start with torques that hold the cables' weight too (they differ from the start torques of torque by up to 0.25 N.m, docs/model.md section 12)" causality="parameter" variability="fixed">
      <Integer start="0"/>
    </ScalarVariable>
    <ScalarVariable name="EA[1]" valueReference="198" description="Axial stiffness of the cable, tension per unit strain (cable_model = 1); default: CASPR's CoGiRo section 8.2051e-6 m2 at 100 GPa" causality="parameter" variability="fixed">
      <Real start="820510.0" unit="N" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="EA[2]" valueReference="199" description="Axial stiffness of the cable, tension per unit strain (cable_model = 1); default: CASPR's CoGiRo section 8.2051e-6 m2 at 100 GPa" causality="parameter" variability="fixed">
      <Real start="820510.0" unit="N" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="EA[3]" valueReference="200" description="Axial stiffness of the cable, tension per unit strain (cable_model = 1); default: CASPR's CoGiRo section 8.2051e-6 m2 at 100 GPa" causality="parameter" variability="fixed">
      <Real start="820510.0" unit="N" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="EA[4]" valueReference="201" description="Axial stiffness of the cable, tension per unit strain (cable_model = 1); default: CASPR's CoGiRo section 8.2051e-6 m2 at 100 GPa" causality="parameter" variability="fixed">
      <Real start="820510.0" unit="N" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="EA[5]" valueReference="202" description="Axial stiffness of the cable, tension per unit strain (cable_model = 1); default: CASPR's CoGiRo section 8.2051e-6 m2 at 100 GPa" causality="parameter" variability="fixed">
      <Real start="820510.0" unit="N" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="EA[6]" valueReference="203" description="Axial stiffness of the cable, tension per unit strain (cable_model = 1); default: CASPR's CoGiRo section 8.2051e-6 m2 at 100 GPa" causality="parameter" variability="fixed">
      <Real start="820510.0" unit="N" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="EA[7]" valueReference="204" description="Axial stiffness of the cable, tension per unit strain (cable_model = 1); default: CASPR's CoGiRo section 8.2051e-6 m2 at 100 GPa" causality="parameter" variability="fixed">
      <Real start="820510.0" unit="N" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="EA[8]" valueReference="205" description="Axial stiffness of the cable, tension per unit strain (cable_model = 1); default: CASPR's CoGiRo section 8.2051e-6 m2 at 100 GPa" causality="parameter" variability="fixed">
      <Real start="820510.0" unit="N" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="cable_damping[1]" valueReference="206" description="Kelvin-Voigt damping of the cable, tension per unit strain rate (cable_model = 1); default: EA x 2 ms" causality="parameter" variability="fixed">
      <Real start="1641.02" unit="N.s" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="cable_damping[2]" valueReference="207" description="Kelvin-Voigt damping of the cable, tension per unit strain rate (cable_model = 1); default: EA x 2 ms" causality="parameter" variability="fixed">
      <Real start="1641.02" unit="N.s" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="cable_damping[3]" valueReference="208" description="Kelvin-Voigt damping of the cable, tension per unit strain rate (cable_model = 1); default: EA x 2 ms" causality="parameter" variability="fixed">
      <Real start="1641.02" unit="N.s" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="cable_damping[4]" valueReference="209" description="Kelvin-Voigt damping of the cable, tension per unit strain rate (cable_model = 1); default: EA x 2 ms" causality="parameter" variability="fixed">
      <Real start="1641.02" unit="N.s" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="cable_damping[5]" valueReference="210" description="Kelvin-Voigt damping of the cable, tension per unit strain rate (cable_model = 1); default: EA x 2 ms" causality="parameter" variability="fixed">
      <Real start="1641.02" unit="N.s" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="cable_damping[6]" valueReference="211" description="Kelvin-Voigt damping of the cable, tension per unit strain rate (cable_model = 1); default: EA x 2 ms" causality="parameter" variability="fixed">
      <Real start="1641.02" unit="N.s" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="cable_damping[7]" valueReference="212" description="Kelvin-Voigt damping of the cable, tension per unit strain rate (cable_model = 1); default: EA x 2 ms" causality="parameter" variability="fixed">
      <Real start="1641.02" unit="N.s" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="cable_damping[8]" valueReference="213" description="Kelvin-Voigt damping of the cable, tension per unit strain rate (cable_model = 1); default: EA x 2 ms" causality="parameter" variability="fixed">
      <Real start="1641.02" unit="N.s" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="cable_stretch[1]" valueReference="214" description="Cable stretch: cable_length minus unstretched_length (0 with rigid cables; negative when slack)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="cable_stretch[2]" valueReference="215" description="Cable stretch: cable_length minus unstretched_length (0 with rigid cables; negative when slack)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="cable_stretch[3]" valueReference="216" description="Cable stretch: cable_length minus unstretched_length (0 with rigid cables; negative when slack)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="cable_stretch[4]" valueReference="217" description="Cable stretch: cable_length minus unstretched_length (0 with rigid cables; negative when slack)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="cable_stretch[5]" valueReference="218" description="Cable stretch: cable_length minus unstretched_length (0 with rigid cables; negative when slack)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="cable_stretch[6]" valueReference="219" description="Cable stretch: cable_length minus unstretched_length (0 with rigid cables; negative when slack)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="cable_stretch[7]" valueReference="220" description="Cable stretch: cable_length minus unstretched_length (0 with rigid cables; negative when slack)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="cable_stretch[8]" valueReference="221" description="Cable stretch: cable_length minus unstretched_length (0 with rigid cables; negative when slack)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="unstretched_length[1]" valueReference="222" description="Unstretched cable length out of the drum, r winch_angle (cable_length with rigid cables)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="unstretched_length[2]" valueReference="223" description="Unstretched cable length out of the drum, r winch_angle (cable_length with rigid cables)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="unstretched_length[3]" valueReference="224" description="Unstretched cable length out of the drum, r winch_angle (cable_length with rigid cables)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="unstretched_length[4]" valueReference="225" description="Unstretched cable length out of the drum, r winch_angle (cable_length with rigid cables)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="unstretched_length[5]" valueReference="226" description="Unstretched cable length out of the drum, r winch_angle (cable_length with rigid cables)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="unstretched_length[6]" valueReference="227" description="Unstretched cable length out of the drum, r winch_angle (cable_length with rigid cables)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="unstretched_length[7]" valueReference="228" description="Unstretched cable length out of the drum, r winch_angle (cable_length with rigid cables)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="unstretched_length[8]" valueReference="229" description="Unstretched cable length out of the drum, r winch_angle (cable_length with rigid cables)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="cable_linear_mass[1]" valueReference="230" description="Mass of the cable per unit unstretched length (cable_model = 2); default: steel, 7850 kg/m3 x CASPR's CoGiRo section 8.2051e-6 m2" causality="parameter" variability="fixed">
      <Real start="0.064410035" unit="kg/m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="cable_linear_mass[2]" valueReference="231" description="Mass of the cable per unit unstretched length (cable_model = 2); default: steel, 7850 kg/m3 x CASPR's CoGiRo section 8.2051e-6 m2" causality="parameter" variability="fixed">
      <Real start="0.064410035" unit="kg/m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="cable_linear_mass[3]" valueReference="232" description="Mass of the cable per unit unstretched length (cable_model = 2); default: steel, 7850 kg/m3 x CASPR's CoGiRo section 8.2051e-6 m2" causality="parameter" variability="fixed">
      <Real start="0.064410035" unit="kg/m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="cable_linear_mass[4]" valueReference="233" description="Mass of the cable per unit unstretched length (cable_model = 2); default: steel, 7850 kg/m3 x CASPR's CoGiRo section 8.2051e-6 m2" causality="parameter" variability="fixed">
      <Real start="0.064410035" unit="kg/m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="cable_linear_mass[5]" valueReference="234" description="Mass of the cable per unit unstretched length (cable_model = 2); default: steel, 7850 kg/m3 x CASPR's CoGiRo section 8.2051e-6 m2" causality="parameter" variability="fixed">
      <Real start="0.064410035" unit="kg/m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="cable_linear_mass[6]" valueReference="235" description="Mass of the cable per unit unstretched length (cable_model = 2); default: steel, 7850 kg/m3 x CASPR's CoGiRo section 8.2051e-6 m2" causality="parameter" variability="fixed">
      <Real start="0.064410035" unit="kg/m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="cable_linear_mass[7]" valueReference="236" description="Mass of the cable per unit unstretched length (cable_model = 2); default: steel, 7850 kg/m3 x CASPR's CoGiRo section 8.2051e-6 m2" causality="parameter" variability="fixed">
      <Real start="0.064410035" unit="kg/m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="cable_linear_mass[8]" valueReference="237" description="Mass of the cable per unit unstretched length (cable_model = 2); default: steel, 7850 kg/m3 x CASPR's CoGiRo section 8.2051e-6 m2" causality="parameter" variability="fixed">
      <Real start="0.064410035" unit="kg/m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="cable_sag[1]" valueReference="238" description="Vertical distance from the chord down to the cable at mid-span (cable_model = 2; 0 otherwise)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="cable_sag[2]" valueReference="239" description="Vertical distance from the chord down to the cable at mid-span (cable_model = 2; 0 otherwise)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="cable_sag[3]" valueReference="240" description="Vertical distance from the chord down to the cable at mid-span (cable_model = 2; 0 otherwise)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="cable_sag[4]" valueReference="241" description="Vertical distance from the chord down to the cable at mid-span (cable_model = 2; 0 otherwise)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="cable_sag[5]" valueReference="242" description="Vertical distance from the chord down to the cable at mid-span (cable_model = 2; 0 otherwise)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="cable_sag[6]" valueReference="243" description="Vertical distance from the chord down to the cable at mid-span (cable_model = 2; 0 otherwise)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="cable_sag[7]" valueReference="244" description="Vertical distance from the chord down to the cable at mid-span (cable_model = 2; 0 otherwise)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="cable_sag[8]" valueReference="245" description="Vertical distance from the chord down to the cable at mid-span (cable_model = 2; 0 otherwise)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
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
      <Unknown index="146" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="147" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="148" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="149" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="150" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="151" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="152" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="153" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="154" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="155" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="156" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="157" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="158" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="159" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="160" dependencies=""/>
      <Unknown index="161" dependencies=""/>
      <Unknown index="162" dependencies=""/>
      <Unknown index="163" dependencies=""/>
      <Unknown index="164" dependencies=""/>
      <Unknown index="165" dependencies=""/>
      <Unknown index="166" dependencies=""/>
      <Unknown index="167" dependencies=""/>
      <Unknown index="168" dependencies=""/>
      <Unknown index="169" dependencies=""/>
      <Unknown index="170" dependencies=""/>
      <Unknown index="171" dependencies=""/>
      <Unknown index="172" dependencies=""/>
      <Unknown index="173" dependencies=""/>
      <Unknown index="174" dependencies=""/>
      <Unknown index="175" dependencies=""/>
      <Unknown index="176" dependencies=""/>
      <Unknown index="177" dependencies=""/>
      <Unknown index="178" dependencies=""/>
      <Unknown index="179" dependencies=""/>
      <Unknown index="180" dependencies=""/>
      <Unknown index="181" dependencies=""/>
      <Unknown index="182" dependencies=""/>
      <Unknown index="183" dependencies=""/>
      <Unknown index="184" dependencies=""/>
      <Unknown index="185" dependencies=""/>
      <Unknown index="186" dependencies=""/>
      <Unknown index="187" dependencies=""/>
      <Unknown index="188" dependencies=""/>
      <Unknown index="189" dependencies=""/>
      <Unknown index="190" dependencies=""/>
      <Unknown index="191" dependencies=""/>
      <Unknown index="192" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="193" dependencies=""/>
      <Unknown index="196" dependencies=""/>
      <Unknown index="197" dependencies=""/>
      <Unknown index="215" dependencies=""/>
      <Unknown index="216" dependencies=""/>
      <Unknown index="217" dependencies=""/>
      <Unknown index="218" dependencies=""/>
      <Unknown index="219" dependencies=""/>
      <Unknown index="220" dependencies=""/>
      <Unknown index="221" dependencies=""/>
      <Unknown index="222" dependencies=""/>
      <Unknown index="223" dependencies=""/>
      <Unknown index="224" dependencies=""/>
      <Unknown index="225" dependencies=""/>
      <Unknown index="226" dependencies=""/>
      <Unknown index="227" dependencies=""/>
      <Unknown index="228" dependencies=""/>
      <Unknown index="229" dependencies=""/>
      <Unknown index="230" dependencies=""/>
      <Unknown index="239" dependencies=""/>
      <Unknown index="240" dependencies=""/>
      <Unknown index="241" dependencies=""/>
      <Unknown index="242" dependencies=""/>
      <Unknown index="243" dependencies=""/>
      <Unknown index="244" dependencies=""/>
      <Unknown index="245" dependencies=""/>
      <Unknown index="246" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="134" dependencies="122" dependenciesKind="dependent"/>
      <Unknown index="135" dependencies="123" dependenciesKind="dependent"/>
      <Unknown index="136" dependencies="124" dependenciesKind="dependent"/>
      <Unknown index="137" dependencies="125" dependenciesKind="dependent"/>
      <Unknown index="138" dependencies="126" dependenciesKind="dependent"/>
      <Unknown index="139" dependencies="127" dependenciesKind="dependent"/>
      <Unknown index="140" dependencies="128" dependenciesKind="dependent"/>
      <Unknown index="141" dependencies="129" dependenciesKind="dependent"/>
      <Unknown index="142" dependencies="130" dependenciesKind="dependent"/>
      <Unknown index="143" dependencies="131" dependenciesKind="dependent"/>
      <Unknown index="144" dependencies="132" dependenciesKind="dependent"/>
      <Unknown index="145" dependencies="133" dependenciesKind="dependent"/>
      <Unknown index="146" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 122 123 124 125 126 127 128 129 130 131 132 133 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 231 232 233 234 235 236 237 238" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="147" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 122 123 124 125 126 127 128 129 130 131 132 133 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 231 232 233 234 235 236 237 238" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="148" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 122 123 124 125 126 127 128 129 130 131 132 133 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 231 232 233 234 235 236 237 238" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="149" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 122 123 124 125 126 127 128 129 130 131 132 133 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 231 232 233 234 235 236 237 238" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="150" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 122 123 124 125 126 127 128 129 130 131 132 133 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 231 232 233 234 235 236 237 238" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="151" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 122 123 124 125 126 127 128 129 130 131 132 133 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 231 232 233 234 235 236 237 238" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="152" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 122 123 124 125 126 127 128 129 130 131 132 133 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 231 232 233 234 235 236 237 238" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="153" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 122 123 124 125 126 127 128 129 130 131 132 133 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 231 232 233 234 235 236 237 238" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="154" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 122 123 124 125 126 127 128 129 130 131 132 133 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 231 232 233 234 235 236 237 238" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="155" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 122 123 124 125 126 127 128 129 130 131 132 133 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 231 232 233 234 235 236 237 238" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="156" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 122 123 124 125 126 127 128 129 130 131 132 133 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 231 232 233 234 235 236 237 238" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="157" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 122 123 124 125 126 127 128 129 130 131 132 133 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 231 232 233 234 235 236 237 238" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="158" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 122 123 124 125 126 127 128 129 130 131 132 133 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 231 232 233 234 235 236 237 238" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="159" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 122 123 124 125 126 127 128 129 130 131 132 133 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 231 232 233 234 235 236 237 238" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="160" dependencies="62 63 64 86 87 88 122 123 124 125 126 127" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="161" dependencies="65 66 67 89 90 91 122 123 124 125 126 127" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="162" dependencies="68 69 70 92 93 94 122 123 124 125 126 127" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="163" dependencies="71 72 73 95 96 97 122 123 124 125 126 127" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="164" dependencies="74 75 76 98 99 100 122 123 124 125 126 127" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="165" dependencies="77 78 79 101 102 103 122 123 124 125 126 127" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="166" dependencies="80 81 82 104 105 106 122 123 124 125 126 127" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="167" dependencies="83 84 85 107 108 109 122 123 124 125 126 127" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="168" dependencies="62 63 64 86 87 88 122 123 124 125 126 127 128 129 130 131 132 133" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="169" dependencies="65 66 67 89 90 91 122 123 124 125 126 127 128 129 130 131 132 133" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="170" dependencies="68 69 70 92 93 94 122 123 124 125 126 127 128 129 130 131 132 133" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="171" dependencies="71 72 73 95 96 97 122 123 124 125 126 127 128 129 130 131 132 133" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="172" dependencies="74 75 76 98 99 100 122 123 124 125 126 127 128 129 130 131 132 133" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="173" dependencies="77 78 79 101 102 103 122 123 124 125 126 127 128 129 130 131 132 133" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="174" dependencies="80 81 82 104 105 106 122 123 124 125 126 127 128 129 130 131 132 133" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="175" dependencies="83 84 85 107 108 109 122 123 124 125 126 127 128 129 130 131 132 133" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="176" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 122 123 124 125 126 127 128 129 130 131 132 133 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 231 232 233 234 235 236 237 238" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="177" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 122 123 124 125 126 127 128 129 130 131 132 133 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 231 232 233 234 235 236 237 238" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="178" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 122 123 124 125 126 127 128 129 130 131 132 133 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 231 232 233 234 235 236 237 238" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="179" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 122 123 124 125 126 127 128 129 130 131 132 133 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 231 232 233 234 235 236 237 238" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="180" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 122 123 124 125 126 127 128 129 130 131 132 133 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 231 232 233 234 235 236 237 238" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="181" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 122 123 124 125 126 127 128 129 130 131 132 133 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 231 232 233 234 235 236 237 238" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="182" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 122 123 124 125 126 127 128 129 130 131 132 133 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 231 232 233 234 235 236 237 238" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="183" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 122 123 124 125 126 127 128 129 130 131 132 133 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 231 232 233 234 235 236 237 238" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="184" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 122 123 124 125 126 127 128 129 130 131 132 133 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 231 232 233 234 235 236 237 238" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="185" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 122 123 124 125 126 127 128 129 130 131 132 133 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 231 232 233 234 235 236 237 238" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="186" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 122 123 124 125 126 127 128 129 130 131 132 133 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 231 232 233 234 235 236 237 238" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="187" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 122 123 124 125 126 127 128 129 130 131 132 133 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 231 232 233 234 235 236 237 238" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="188" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 122 123 124 125 126 127 128 129 130 131 132 133 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 231 232 233 234 235 236 237 238" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="189" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 122 123 124 125 126 127 128 129 130 131 132 133 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 231 232 233 234 235 236 237 238" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="190" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 122 123 124 125 126 127 128 129 130 131 132 133 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 231 232 233 234 235 236 237 238" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="191" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 122 123 124 125 126 127 128 129 130 131 132 133 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 231 232 233 234 235 236 237 238" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="192" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 122 123 124 125 126 127 128 129 130 131 132 133 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 231 232 233 234 235 236 237 238" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="193" dependencies="35 36 37" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="196" dependencies=""/>
      <Unknown index="197" dependencies=""/>
      <Unknown index="215" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 122 123 124 125 126 127 128 129 130 131 132 133 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 231 232 233 234 235 236 237 238" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="216" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 122 123 124 125 126 127 128 129 130 131 132 133 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 231 232 233 234 235 236 237 238" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="217" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 122 123 124 125 126 127 128 129 130 131 132 133 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 231 232 233 234 235 236 237 238" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="218" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 122 123 124 125 126 127 128 129 130 131 132 133 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 231 232 233 234 235 236 237 238" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="219" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 122 123 124 125 126 127 128 129 130 131 132 133 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 231 232 233 234 235 236 237 238" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="220" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 122 123 124 125 126 127 128 129 130 131 132 133 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 231 232 233 234 235 236 237 238" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="221" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 122 123 124 125 126 127 128 129 130 131 132 133 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 231 232 233 234 235 236 237 238" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="222" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 122 123 124 125 126 127 128 129 130 131 132 133 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 231 232 233 234 235 236 237 238" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="223" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 122 123 124 125 126 127 128 129 130 131 132 133 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 231 232 233 234 235 236 237 238" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="224" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 122 123 124 125 126 127 128 129 130 131 132 133 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 231 232 233 234 235 236 237 238" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="225" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 122 123 124 125 126 127 128 129 130 131 132 133 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 231 232 233 234 235 236 237 238" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="226" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 122 123 124 125 126 127 128 129 130 131 132 133 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 231 232 233 234 235 236 237 238" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="227" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 122 123 124 125 126 127 128 129 130 131 132 133 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 231 232 233 234 235 236 237 238" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="228" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 122 123 124 125 126 127 128 129 130 131 132 133 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 231 232 233 234 235 236 237 238" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="229" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 122 123 124 125 126 127 128 129 130 131 132 133 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 231 232 233 234 235 236 237 238" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="230" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 122 123 124 125 126 127 128 129 130 131 132 133 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 231 232 233 234 235 236 237 238" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="239" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 122 123 124 125 126 127 128 129 130 131 132 133 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 231 232 233 234 235 236 237 238" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="240" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 122 123 124 125 126 127 128 129 130 131 132 133 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 231 232 233 234 235 236 237 238" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="241" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 122 123 124 125 126 127 128 129 130 131 132 133 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 231 232 233 234 235 236 237 238" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="242" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 122 123 124 125 126 127 128 129 130 131 132 133 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 231 232 233 234 235 236 237 238" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="243" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 122 123 124 125 126 127 128 129 130 131 132 133 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 231 232 233 234 235 236 237 238" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="244" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 122 123 124 125 126 127 128 129 130 131 132 133 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 231 232 233 234 235 236 237 238" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="245" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 122 123 124 125 126 127 128 129 130 131 132 133 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 231 232 233 234 235 236 237 238" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="246" dependencies="15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 122 123 124 125 126 127 128 129 130 131 132 133 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 231 232 233 234 235 236 237 238" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
