<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="CoGiRo adaptive terminal sliding mode controller" guid="{67f07a6a-ffca-d4d4-a05e-a0d33a428497}" description="Adaptive non-singular terminal sliding mode control (or, by the law parameter, computed torque with PID or classical sliding mode) with feasible-polygon tension distribution and the pick-and-place trajectory of CoGiRo (El-Ghazaly, Gouttefarde, Creuze 2014)" author="cogiro-fmi contributors" version="0.1.0" license="MIT OR Apache-2.0" generationTool="fmi2-export (cogiro-fmi 0.1.0)" generationDateAndTime="2026-12-14T00:00:00Z" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="cogiro_controller" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
  <DefaultExperiment startTime="0.0" stopTime="108.30885286770429" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="pose[1]" valueReference="0" description="Measured platform pose (x)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="pose[2]" valueReference="1" description="Measured platform pose (y)" causality="input" variability="continuous">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="pose[3]" valueReference="2" description="Measured platform pose (z)" causality="input" variability="continuous">
      <Real start="1.296" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="pose[4]" valueReference="3" description="Measured platform pose (phi)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="pose[5]" valueReference="4" description="Measured platform pose (theta)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="pose[6]" valueReference="5" description="Measured platform pose (psi)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="velocity[1]" valueReference="6" description="Measured pose rate (Euler-angle rates) (x)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="velocity[2]" valueReference="7" description="Measured pose rate (Euler-angle rates) (y)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="velocity[3]" valueReference="8" description="Measured pose rate (Euler-angle rates) (z)" causality="input" variability="continuous">
      <Real start="0.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="velocity[4]" valueReference="9" description="Measured pose rate (Euler-angle rates) (phi)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="velocity[5]" valueReference="10" description="Measured pose rate (Euler-angle rates) (theta)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="velocity[6]" valueReference="11" description="Measured pose rate (Euler-angle rates) (psi)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="beta" valueReference="12" description="Sliding surface gain beta &gt; 0, eq. (36) (Table 6)" causality="parameter" variability="tunable">
      <Real start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="gamma" valueReference="13" description="Sliding surface exponent gamma in (1, 2), eq. (36) (Table 6)" causality="parameter" variability="tunable">
      <Real start="1.5"/>
    </ScalarVariable>
    <ScalarVariable name="rho" valueReference="14" description="Reaching law exponent rho in (0, 1), eq. (51) (Table 6)" causality="parameter" variability="tunable">
      <Real start="0.33"/>
    </ScalarVariable>
    <ScalarVariable name="K1[1]" valueReference="15" description="Linear reaching gain K1 [N/m or N.m/rad], eq. (51) (Table 6) (x)" causality="parameter" variability="tunable">
      <Real start="70.0"/>
    </ScalarVariable>
    <ScalarVariable name="K1[2]" valueReference="16" description="Linear reaching gain K1 [N/m or N.m/rad], eq. (51) (Table 6) (y)" causality="parameter" variability="tunable">
      <Real start="70.0"/>
    </ScalarVariable>
    <ScalarVariable name="K1[3]" valueReference="17" description="Linear reaching gain K1 [N/m or N.m/rad], eq. (51) (Table 6) (z)" causality="parameter" variability="tunable">
      <Real start="105.0"/>
    </ScalarVariable>
    <ScalarVariable name="K1[4]" valueReference="18" description="Linear reaching gain K1 [N/m or N.m/rad], eq. (51) (Table 6) (phi)" causality="parameter" variability="tunable">
      <Real start="105.0"/>
    </ScalarVariable>
    <ScalarVariable name="K1[5]" valueReference="19" description="Linear reaching gain K1 [N/m or N.m/rad], eq. (51) (Table 6) (theta)" causality="parameter" variability="tunable">
      <Real start="105.0"/>
    </ScalarVariable>
    <ScalarVariable name="K1[6]" valueReference="20" description="Linear reaching gain K1 [N/m or N.m/rad], eq. (51) (Table 6) (psi)" causality="parameter" variability="tunable">
      <Real start="70.0"/>
    </ScalarVariable>
    <ScalarVariable name="K2[1]" valueReference="21" description="Terminal reaching gain K2, eq. (51) (Table 6) (x)" causality="parameter" variability="tunable">
      <Real start="25.0"/>
    </ScalarVariable>
    <ScalarVariable name="K2[2]" valueReference="22" description="Terminal reaching gain K2, eq. (51) (Table 6) (y)" causality="parameter" variability="tunable">
      <Real start="25.0"/>
    </ScalarVariable>
    <ScalarVariable name="K2[3]" valueReference="23" description="Terminal reaching gain K2, eq. (51) (Table 6) (z)" causality="parameter" variability="tunable">
      <Real start="37.5"/>
    </ScalarVariable>
    <ScalarVariable name="K2[4]" valueReference="24" description="Terminal reaching gain K2, eq. (51) (Table 6) (phi)" causality="parameter" variability="tunable">
      <Real start="25.0"/>
    </ScalarVariable>
    <ScalarVariable name="K2[5]" valueReference="25" description="Terminal reaching gain K2, eq. (51) (Table 6) (theta)" causality="parameter" variability="tunable">
      <Real start="25.0"/>
    </ScalarVariable>
    <ScalarVariable name="K2[6]" valueReference="26" description="Terminal reaching gain K2, eq. (51) (Table 6) (psi)" causality="parameter" variability="tunable">
      <Real start="30.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda[1]" valueReference="27" description="Adaptation gain (Table 6; the mass gain is ours, see docs/model.md) (XX)" causality="parameter" variability="tunable">
      <Real start="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda[2]" valueReference="28" description="Adaptation gain (Table 6; the mass gain is ours, see docs/model.md) (XY)" causality="parameter" variability="tunable">
      <Real start="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda[3]" valueReference="29" description="Adaptation gain (Table 6; the mass gain is ours, see docs/model.md) (XZ)" causality="parameter" variability="tunable">
      <Real start="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda[4]" valueReference="30" description="Adaptation gain (Table 6; the mass gain is ours, see docs/model.md) (YY)" causality="parameter" variability="tunable">
      <Real start="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda[5]" valueReference="31" description="Adaptation gain (Table 6; the mass gain is ours, see docs/model.md) (YZ)" causality="parameter" variability="tunable">
      <Real start="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda[6]" valueReference="32" description="Adaptation gain (Table 6; the mass gain is ours, see docs/model.md) (ZZ)" causality="parameter" variability="tunable">
      <Real start="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda[7]" valueReference="33" description="Adaptation gain (Table 6; the mass gain is ours, see docs/model.md) (MX)" causality="parameter" variability="tunable">
      <Real start="200.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda[8]" valueReference="34" description="Adaptation gain (Table 6; the mass gain is ours, see docs/model.md) (MY)" causality="parameter" variability="tunable">
      <Real start="200.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda[9]" valueReference="35" description="Adaptation gain (Table 6; the mass gain is ours, see docs/model.md) (MZ)" causality="parameter" variability="tunable">
      <Real start="200.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda[10]" valueReference="36" description="Adaptation gain (Table 6; the mass gain is ours, see docs/model.md) (M)" causality="parameter" variability="tunable">
      <Real start="200.0"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda[11]" valueReference="37" description="Adaptation gain (Table 6; the mass gain is ours, see docs/model.md) (Ia[1])" causality="parameter" variability="tunable">
      <Real start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda[12]" valueReference="38" description="Adaptation gain (Table 6; the mass gain is ours, see docs/model.md) (Ia[2])" causality="parameter" variability="tunable">
      <Real start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda[13]" valueReference="39" description="Adaptation gain (Table 6; the mass gain is ours, see docs/model.md) (Ia[3])" causality="parameter" variability="tunable">
      <Real start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda[14]" valueReference="40" description="Adaptation gain (Table 6; the mass gain is ours, see docs/model.md) (Ia[4])" causality="parameter" variability="tunable">
      <Real start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda[15]" valueReference="41" description="Adaptation gain (Table 6; the mass gain is ours, see docs/model.md) (Ia[5])" causality="parameter" variability="tunable">
      <Real start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda[16]" valueReference="42" description="Adaptation gain (Table 6; the mass gain is ours, see docs/model.md) (Ia[6])" causality="parameter" variability="tunable">
      <Real start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda[17]" valueReference="43" description="Adaptation gain (Table 6; the mass gain is ours, see docs/model.md) (Ia[7])" causality="parameter" variability="tunable">
      <Real start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda[18]" valueReference="44" description="Adaptation gain (Table 6; the mass gain is ours, see docs/model.md) (Ia[8])" causality="parameter" variability="tunable">
      <Real start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda[19]" valueReference="45" description="Adaptation gain (Table 6; the mass gain is ours, see docs/model.md) (Fv[1])" causality="parameter" variability="tunable">
      <Real start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda[20]" valueReference="46" description="Adaptation gain (Table 6; the mass gain is ours, see docs/model.md) (Fv[2])" causality="parameter" variability="tunable">
      <Real start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda[21]" valueReference="47" description="Adaptation gain (Table 6; the mass gain is ours, see docs/model.md) (Fv[3])" causality="parameter" variability="tunable">
      <Real start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda[22]" valueReference="48" description="Adaptation gain (Table 6; the mass gain is ours, see docs/model.md) (Fv[4])" causality="parameter" variability="tunable">
      <Real start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda[23]" valueReference="49" description="Adaptation gain (Table 6; the mass gain is ours, see docs/model.md) (Fv[5])" causality="parameter" variability="tunable">
      <Real start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda[24]" valueReference="50" description="Adaptation gain (Table 6; the mass gain is ours, see docs/model.md) (Fv[6])" causality="parameter" variability="tunable">
      <Real start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda[25]" valueReference="51" description="Adaptation gain (Table 6; the mass gain is ours, see docs/model.md) (Fv[7])" causality="parameter" variability="tunable">
      <Real start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda[26]" valueReference="52" description="Adaptation gain (Table 6; the mass gain is ours, see docs/model.md) (Fv[8])" causality="parameter" variability="tunable">
      <Real start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda[27]" valueReference="53" description="Adaptation gain (Table 6; the mass gain is ours, see docs/model.md) (Fc[1])" causality="parameter" variability="tunable">
      <Real start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda[28]" valueReference="54" description="Adaptation gain (Table 6; the mass gain is ours, see docs/model.md) (Fc[2])" causality="parameter" variability="tunable">
      <Real start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda[29]" valueReference="55" description="Adaptation gain (Table 6; the mass gain is ours, see docs/model.md) (Fc[3])" causality="parameter" variability="tunable">
      <Real start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda[30]" valueReference="56" description="Adaptation gain (Table 6; the mass gain is ours, see docs/model.md) (Fc[4])" causality="parameter" variability="tunable">
      <Real start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda[31]" valueReference="57" description="Adaptation gain (Table 6; the mass gain is ours, see docs/model.md) (Fc[5])" causality="parameter" variability="tunable">
      <Real start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda[32]" valueReference="58" description="Adaptation gain (Table 6; the mass gain is ours, see docs/model.md) (Fc[6])" causality="parameter" variability="tunable">
      <Real start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda[33]" valueReference="59" description="Adaptation gain (Table 6; the mass gain is ours, see docs/model.md) (Fc[7])" causality="parameter" variability="tunable">
      <Real start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="Lambda[34]" valueReference="60" description="Adaptation gain (Table 6; the mass gain is ours, see docs/model.md) (Fc[8])" causality="parameter" variability="tunable">
      <Real start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="chi_hat_start[1]" valueReference="61" description="Initial parameter estimate (default 0.8 times the true no-load values) (XX)" causality="parameter" variability="fixed">
      <Real start="49.6" unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="chi_hat_start[2]" valueReference="62" description="Initial parameter estimate (default 0.8 times the true no-load values) (XY)" causality="parameter" variability="fixed">
      <Real start="-0.256" unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="chi_hat_start[3]" valueReference="63" description="Initial parameter estimate (default 0.8 times the true no-load values) (XZ)" causality="parameter" variability="fixed">
      <Real start="-0.016" unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="chi_hat_start[4]" valueReference="64" description="Initial parameter estimate (default 0.8 times the true no-load values) (YY)" causality="parameter" variability="fixed">
      <Real start="48.0" unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="chi_hat_start[5]" valueReference="65" description="Initial parameter estimate (default 0.8 times the true no-load values) (YZ)" causality="parameter" variability="fixed">
      <Real start="3.6" unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="chi_hat_start[6]" valueReference="66" description="Initial parameter estimate (default 0.8 times the true no-load values) (ZZ)" causality="parameter" variability="fixed">
      <Real start="17.6" unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="chi_hat_start[7]" valueReference="67" description="Initial parameter estimate (default 0.8 times the true no-load values) (MX)" causality="parameter" variability="fixed">
      <Real start="0.0" unit="kg.m"/>
    </ScalarVariable>
    <ScalarVariable name="chi_hat_start[8]" valueReference="68" description="Initial parameter estimate (default 0.8 times the true no-load values) (MY)" causality="parameter" variability="fixed">
      <Real start="-6.0" unit="kg.m"/>
    </ScalarVariable>
    <ScalarVariable name="chi_hat_start[9]" valueReference="69" description="Initial parameter estimate (default 0.8 times the true no-load values) (MZ)" causality="parameter" variability="fixed">
      <Real start="0.0" unit="kg.m"/>
    </ScalarVariable>
    <ScalarVariable name="chi_hat_start[10]" valueReference="70" description="Initial parameter estimate (default 0.8 times the true no-load values) (M)" causality="parameter" variability="fixed">
      <Real start="63.2" unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="chi_hat_start[11]" valueReference="71" description="Initial parameter estimate (default 0.8 times the true no-load values) (Ia[1])" causality="parameter" variability="fixed">
      <Real start="0.02488" unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="chi_hat_start[12]" valueReference="72" description="Initial parameter estimate (default 0.8 times the true no-load values) (Ia[2])" causality="parameter" variability="fixed">
      <Real start="0.02488" unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="chi_hat_start[13]" valueReference="73" description="Initial parameter estimate (default 0.8 times the true no-load values) (Ia[3])" causality="parameter" variability="fixed">
      <Real start="0.02488" unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="chi_hat_start[14]" valueReference="74" description="Initial parameter estimate (default 0.8 times the true no-load values) (Ia[4])" causality="parameter" variability="fixed">
      <Real start="0.02488" unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="chi_hat_start[15]" valueReference="75" description="Initial parameter estimate (default 0.8 times the true no-load values) (Ia[5])" causality="parameter" variability="fixed">
      <Real start="0.02488" unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="chi_hat_start[16]" valueReference="76" description="Initial parameter estimate (default 0.8 times the true no-load values) (Ia[6])" causality="parameter" variability="fixed">
      <Real start="0.02488" unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="chi_hat_start[17]" valueReference="77" description="Initial parameter estimate (default 0.8 times the true no-load values) (Ia[7])" causality="parameter" variability="fixed">
      <Real start="0.02488" unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="chi_hat_start[18]" valueReference="78" description="Initial parameter estimate (default 0.8 times the true no-load values) (Ia[8])" causality="parameter" variability="fixed">
      <Real start="0.02488" unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="chi_hat_start[19]" valueReference="79" description="Initial parameter estimate (default 0.8 times the true no-load values) (Fv[1])" causality="parameter" variability="fixed">
      <Real start="0.016" unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="chi_hat_start[20]" valueReference="80" description="Initial parameter estimate (default 0.8 times the true no-load values) (Fv[2])" causality="parameter" variability="fixed">
      <Real start="0.016" unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="chi_hat_start[21]" valueReference="81" description="Initial parameter estimate (default 0.8 times the true no-load values) (Fv[3])" causality="parameter" variability="fixed">
      <Real start="0.016" unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="chi_hat_start[22]" valueReference="82" description="Initial parameter estimate (default 0.8 times the true no-load values) (Fv[4])" causality="parameter" variability="fixed">
      <Real start="0.016" unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="chi_hat_start[23]" valueReference="83" description="Initial parameter estimate (default 0.8 times the true no-load values) (Fv[5])" causality="parameter" variability="fixed">
      <Real start="0.016" unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="chi_hat_start[24]" valueReference="84" description="Initial parameter estimate (default 0.8 times the true no-load values) (Fv[6])" causality="parameter" variability="fixed">
      <Real start="0.016" unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="chi_hat_start[25]" valueReference="85" description="Initial parameter estimate (default 0.8 times the true no-load values) (Fv[7])" causality="parameter" variability="fixed">
      <Real start="0.016" unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="chi_hat_start[26]" valueReference="86" description="Initial parameter estimate (default 0.8 times the true no-load values) (Fv[8])" causality="parameter" variability="fixed">
      <Real start="0.016" unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="chi_hat_start[27]" valueReference="87" description="Initial parameter estimate (default 0.8 times the true no-load values) (Fc[1])" causality="parameter" variability="fixed">
      <Real start="2.4000000000000004" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="chi_hat_start[28]" valueReference="88" description="Initial parameter estimate (default 0.8 times the true no-load values) (Fc[2])" causality="parameter" variability="fixed">
      <Real start="2.4000000000000004" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="chi_hat_start[29]" valueReference="89" description="Initial parameter estimate (default 0.8 times the true no-load values) (Fc[3])" causality="parameter" variability="fixed">
      <Real start="2.4000000000000004" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="chi_hat_start[30]" valueReference="90" description="Initial parameter estimate (default 0.8 times the true no-load values) (Fc[4])" causality="parameter" variability="fixed">
      <Real start="2.4000000000000004" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="chi_hat_start[31]" valueReference="91" description="Initial parameter estimate (default 0.8 times the true no-load values) (Fc[5])" causality="parameter" variability="fixed">
      <Real start="2.4000000000000004" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="chi_hat_start[32]" valueReference="92" description="Initial parameter estimate (default 0.8 times the true no-load values) (Fc[6])" causality="parameter" variability="fixed">
      <Real start="2.4000000000000004" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="chi_hat_start[33]" valueReference="93" description="Initial parameter estimate (default 0.8 times the true no-load values) (Fc[7])" causality="parameter" variability="fixed">
      <Real start="2.4000000000000004" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="chi_hat_start[34]" valueReference="94" description="Initial parameter estimate (default 0.8 times the true no-load values) (Fc[8])" causality="parameter" variability="fixed">
      <Real start="2.4000000000000004" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="t_min" valueReference="95" description="Lowest admissible cable tension" causality="parameter" variability="fixed">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="t_max" valueReference="96" description="Highest admissible cable tension" causality="parameter" variability="fixed">
      <Real start="5000.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="base_point[1,1]" valueReference="97" description="Cable exit point A_i on the frame, base frame (Table 1)" causality="parameter" variability="fixed">
      <Real start="-7.5" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="base_point[1,2]" valueReference="98" description="Cable exit point A_i on the frame, base frame (Table 1)" causality="parameter" variability="fixed">
      <Real start="-5.5" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="base_point[1,3]" valueReference="99" description="Cable exit point A_i on the frame, base frame (Table 1)" causality="parameter" variability="fixed">
      <Real start="6.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="base_point[2,1]" valueReference="100" description="Cable exit point A_i on the frame, base frame (Table 1)" causality="parameter" variability="fixed">
      <Real start="-7.5" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="base_point[2,2]" valueReference="101" description="Cable exit point A_i on the frame, base frame (Table 1)" causality="parameter" variability="fixed">
      <Real start="-5.5" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="base_point[2,3]" valueReference="102" description="Cable exit point A_i on the frame, base frame (Table 1)" causality="parameter" variability="fixed">
      <Real start="6.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="base_point[3,1]" valueReference="103" description="Cable exit point A_i on the frame, base frame (Table 1)" causality="parameter" variability="fixed">
      <Real start="-7.5" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="base_point[3,2]" valueReference="104" description="Cable exit point A_i on the frame, base frame (Table 1)" causality="parameter" variability="fixed">
      <Real start="5.5" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="base_point[3,3]" valueReference="105" description="Cable exit point A_i on the frame, base frame (Table 1)" causality="parameter" variability="fixed">
      <Real start="6.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="base_point[4,1]" valueReference="106" description="Cable exit point A_i on the frame, base frame (Table 1)" causality="parameter" variability="fixed">
      <Real start="-7.5" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="base_point[4,2]" valueReference="107" description="Cable exit point A_i on the frame, base frame (Table 1)" causality="parameter" variability="fixed">
      <Real start="5.5" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="base_point[4,3]" valueReference="108" description="Cable exit point A_i on the frame, base frame (Table 1)" causality="parameter" variability="fixed">
      <Real start="6.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="base_point[5,1]" valueReference="109" description="Cable exit point A_i on the frame, base frame (Table 1)" causality="parameter" variability="fixed">
      <Real start="7.5" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="base_point[5,2]" valueReference="110" description="Cable exit point A_i on the frame, base frame (Table 1)" causality="parameter" variability="fixed">
      <Real start="5.5" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="base_point[5,3]" valueReference="111" description="Cable exit point A_i on the frame, base frame (Table 1)" causality="parameter" variability="fixed">
      <Real start="6.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="base_point[6,1]" valueReference="112" description="Cable exit point A_i on the frame, base frame (Table 1)" causality="parameter" variability="fixed">
      <Real start="7.5" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="base_point[6,2]" valueReference="113" description="Cable exit point A_i on the frame, base frame (Table 1)" causality="parameter" variability="fixed">
      <Real start="5.5" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="base_point[6,3]" valueReference="114" description="Cable exit point A_i on the frame, base frame (Table 1)" causality="parameter" variability="fixed">
      <Real start="6.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="base_point[7,1]" valueReference="115" description="Cable exit point A_i on the frame, base frame (Table 1)" causality="parameter" variability="fixed">
      <Real start="7.5" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="base_point[7,2]" valueReference="116" description="Cable exit point A_i on the frame, base frame (Table 1)" causality="parameter" variability="fixed">
      <Real start="-5.5" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="base_point[7,3]" valueReference="117" description="Cable exit point A_i on the frame, base frame (Table 1)" causality="parameter" variability="fixed">
      <Real start="6.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="base_point[8,1]" valueReference="118" description="Cable exit point A_i on the frame, base frame (Table 1)" causality="parameter" variability="fixed">
      <Real start="7.5" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="base_point[8,2]" valueReference="119" description="Cable exit point A_i on the frame, base frame (Table 1)" causality="parameter" variability="fixed">
      <Real start="-5.5" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="base_point[8,3]" valueReference="120" description="Cable exit point A_i on the frame, base frame (Table 1)" causality="parameter" variability="fixed">
      <Real start="6.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="platform_point[1,1]" valueReference="121" description="Cable attach point B_i on the platform, platform frame (Table 1)" causality="parameter" variability="fixed">
      <Real start="0.5" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="platform_point[1,2]" valueReference="122" description="Cable attach point B_i on the platform, platform frame (Table 1)" causality="parameter" variability="fixed">
      <Real start="-0.5" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="platform_point[1,3]" valueReference="123" description="Cable attach point B_i on the platform, platform frame (Table 1)" causality="parameter" variability="fixed">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="platform_point[2,1]" valueReference="124" description="Cable attach point B_i on the platform, platform frame (Table 1)" causality="parameter" variability="fixed">
      <Real start="-0.5" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="platform_point[2,2]" valueReference="125" description="Cable attach point B_i on the platform, platform frame (Table 1)" causality="parameter" variability="fixed">
      <Real start="0.5" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="platform_point[2,3]" valueReference="126" description="Cable attach point B_i on the platform, platform frame (Table 1)" causality="parameter" variability="fixed">
      <Real start="1.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="platform_point[3,1]" valueReference="127" description="Cable attach point B_i on the platform, platform frame (Table 1)" causality="parameter" variability="fixed">
      <Real start="-0.5" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="platform_point[3,2]" valueReference="128" description="Cable attach point B_i on the platform, platform frame (Table 1)" causality="parameter" variability="fixed">
      <Real start="-0.5" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="platform_point[3,3]" valueReference="129" description="Cable attach point B_i on the platform, platform frame (Table 1)" causality="parameter" variability="fixed">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="platform_point[4,1]" valueReference="130" description="Cable attach point B_i on the platform, platform frame (Table 1)" causality="parameter" variability="fixed">
      <Real start="0.5" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="platform_point[4,2]" valueReference="131" description="Cable attach point B_i on the platform, platform frame (Table 1)" causality="parameter" variability="fixed">
      <Real start="0.5" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="platform_point[4,3]" valueReference="132" description="Cable attach point B_i on the platform, platform frame (Table 1)" causality="parameter" variability="fixed">
      <Real start="1.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="platform_point[5,1]" valueReference="133" description="Cable attach point B_i on the platform, platform frame (Table 1)" causality="parameter" variability="fixed">
      <Real start="-0.5" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="platform_point[5,2]" valueReference="134" description="Cable attach point B_i on the platform, platform frame (Table 1)" causality="parameter" variability="fixed">
      <Real start="0.5" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="platform_point[5,3]" valueReference="135" description="Cable attach point B_i on the platform, platform frame (Table 1)" causality="parameter" variability="fixed">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="platform_point[6,1]" valueReference="136" description="Cable attach point B_i on the platform, platform frame (Table 1)" causality="parameter" variability="fixed">
      <Real start="0.5" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="platform_point[6,2]" valueReference="137" description="Cable attach point B_i on the platform, platform frame (Table 1)" causality="parameter" variability="fixed">
      <Real start="-0.5" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="platform_point[6,3]" valueReference="138" description="Cable attach point B_i on the platform, platform frame (Table 1)" causality="parameter" variability="fixed">
      <Real start="1.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="platform_point[7,1]" valueReference="139" description="Cable attach point B_i on the platform, platform frame (Table 1)" causality="parameter" variability="fixed">
      <Real start="0.5" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="platform_point[7,2]" valueReference="140" description="Cable attach point B_i on the platform, platform frame (Table 1)" causality="parameter" variability="fixed">
      <Real start="0.5" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="platform_point[7,3]" valueReference="141" description="Cable attach point B_i on the platform, platform frame (Table 1)" causality="parameter" variability="fixed">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="platform_point[8,1]" valueReference="142" description="Cable attach point B_i on the platform, platform frame (Table 1)" causality="parameter" variability="fixed">
      <Real start="-0.5" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="platform_point[8,2]" valueReference="143" description="Cable attach point B_i on the platform, platform frame (Table 1)" causality="parameter" variability="fixed">
      <Real start="-0.5" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="platform_point[8,3]" valueReference="144" description="Cable attach point B_i on the platform, platform frame (Table 1)" causality="parameter" variability="fixed">
      <Real start="1.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="r[1]" valueReference="145" description="Winch transmission ratio r = cable length / winch angle (Table 3)" causality="parameter" variability="fixed">
      <Real start="0.0225" unit="m/rad" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="r[2]" valueReference="146" description="Winch transmission ratio r = cable length / winch angle (Table 3)" causality="parameter" variability="fixed">
      <Real start="0.0225" unit="m/rad" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="r[3]" valueReference="147" description="Winch transmission ratio r = cable length / winch angle (Table 3)" causality="parameter" variability="fixed">
      <Real start="0.0225" unit="m/rad" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="r[4]" valueReference="148" description="Winch transmission ratio r = cable length / winch angle (Table 3)" causality="parameter" variability="fixed">
      <Real start="0.0225" unit="m/rad" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="r[5]" valueReference="149" description="Winch transmission ratio r = cable length / winch angle (Table 3)" causality="parameter" variability="fixed">
      <Real start="0.0225" unit="m/rad" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="r[6]" valueReference="150" description="Winch transmission ratio r = cable length / winch angle (Table 3)" causality="parameter" variability="fixed">
      <Real start="0.0225" unit="m/rad" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="r[7]" valueReference="151" description="Winch transmission ratio r = cable length / winch angle (Table 3)" causality="parameter" variability="fixed">
      <Real start="0.0225" unit="m/rad" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="r[8]" valueReference="152" description="Winch transmission ratio r = cable length / winch angle (Table 3)" causality="parameter" variability="fixed">
      <Real start="0.0225" unit="m/rad" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="g" valueReference="153" description="Gravity acceleration, acting along -z" causality="parameter" variability="fixed">
      <Real start="9.81" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="friction_speed" valueReference="154" description="Coulomb friction regularisation: sign(q_dot) is replaced by tanh(q_dot / friction_speed)" causality="parameter" variability="fixed">
      <Real start="0.05" unit="rad/s" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory_pose[1,1]" valueReference="155" description="Trajectory pose x0, x (Table 4)" causality="parameter" variability="fixed">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory_pose[1,2]" valueReference="156" description="Trajectory pose x0, y (Table 4)" causality="parameter" variability="fixed">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory_pose[1,3]" valueReference="157" description="Trajectory pose x0, z (Table 4)" causality="parameter" variability="fixed">
      <Real start="1.296" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory_pose[1,4]" valueReference="158" description="Trajectory pose x0, phi (Table 4)" causality="parameter" variability="fixed">
      <Real start="0.0" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory_pose[1,5]" valueReference="159" description="Trajectory pose x0, theta (Table 4)" causality="parameter" variability="fixed">
      <Real start="0.0" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory_pose[1,6]" valueReference="160" description="Trajectory pose x0, psi (Table 4)" causality="parameter" variability="fixed">
      <Real start="0.0" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory_pose[2,1]" valueReference="161" description="Trajectory pose x1, x (Table 4)" causality="parameter" variability="fixed">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory_pose[2,2]" valueReference="162" description="Trajectory pose x1, y (Table 4)" causality="parameter" variability="fixed">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory_pose[2,3]" valueReference="163" description="Trajectory pose x1, z (Table 4)" causality="parameter" variability="fixed">
      <Real start="2.296" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory_pose[2,4]" valueReference="164" description="Trajectory pose x1, phi (Table 4)" causality="parameter" variability="fixed">
      <Real start="0.0" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory_pose[2,5]" valueReference="165" description="Trajectory pose x1, theta (Table 4)" causality="parameter" variability="fixed">
      <Real start="0.0" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory_pose[2,6]" valueReference="166" description="Trajectory pose x1, psi (Table 4)" causality="parameter" variability="fixed">
      <Real start="0.0" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory_pose[3,1]" valueReference="167" description="Trajectory pose x2, x (Table 4)" causality="parameter" variability="fixed">
      <Real start="-3.85" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory_pose[3,2]" valueReference="168" description="Trajectory pose x2, y (Table 4)" causality="parameter" variability="fixed">
      <Real start="1.2" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory_pose[3,3]" valueReference="169" description="Trajectory pose x2, z (Table 4)" causality="parameter" variability="fixed">
      <Real start="2.296" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory_pose[3,4]" valueReference="170" description="Trajectory pose x2, phi (Table 4)" causality="parameter" variability="fixed">
      <Real start="0.0" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory_pose[3,5]" valueReference="171" description="Trajectory pose x2, theta (Table 4)" causality="parameter" variability="fixed">
      <Real start="0.0" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory_pose[3,6]" valueReference="172" description="Trajectory pose x2, psi (Table 4)" causality="parameter" variability="fixed">
      <Real start="-0.8000589291142007" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory_pose[4,1]" valueReference="173" description="Trajectory pose x3, x (Table 4)" causality="parameter" variability="fixed">
      <Real start="-3.85" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory_pose[4,2]" valueReference="174" description="Trajectory pose x3, y (Table 4)" causality="parameter" variability="fixed">
      <Real start="1.2" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory_pose[4,3]" valueReference="175" description="Trajectory pose x3, z (Table 4)" causality="parameter" variability="fixed">
      <Real start="1.307" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory_pose[4,4]" valueReference="176" description="Trajectory pose x3, phi (Table 4)" causality="parameter" variability="fixed">
      <Real start="0.0" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory_pose[4,5]" valueReference="177" description="Trajectory pose x3, theta (Table 4)" causality="parameter" variability="fixed">
      <Real start="0.0" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory_pose[4,6]" valueReference="178" description="Trajectory pose x3, psi (Table 4)" causality="parameter" variability="fixed">
      <Real start="-0.8000589291142007" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory_pose[5,1]" valueReference="179" description="Trajectory pose x4, x (Table 4)" causality="parameter" variability="fixed">
      <Real start="-3.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory_pose[5,2]" valueReference="180" description="Trajectory pose x4, y (Table 4)" causality="parameter" variability="fixed">
      <Real start="2.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory_pose[5,3]" valueReference="181" description="Trajectory pose x4, z (Table 4)" causality="parameter" variability="fixed">
      <Real start="1.307" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory_pose[5,4]" valueReference="182" description="Trajectory pose x4, phi (Table 4)" causality="parameter" variability="fixed">
      <Real start="0.0" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory_pose[5,5]" valueReference="183" description="Trajectory pose x4, theta (Table 4)" causality="parameter" variability="fixed">
      <Real start="0.0" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory_pose[5,6]" valueReference="184" description="Trajectory pose x4, psi (Table 4)" causality="parameter" variability="fixed">
      <Real start="-0.8000589291142007" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory_pose[6,1]" valueReference="185" description="Trajectory pose x5, x (Table 4)" causality="parameter" variability="fixed">
      <Real start="-3.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory_pose[6,2]" valueReference="186" description="Trajectory pose x5, y (Table 4)" causality="parameter" variability="fixed">
      <Real start="2.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory_pose[6,3]" valueReference="187" description="Trajectory pose x5, z (Table 4)" causality="parameter" variability="fixed">
      <Real start="1.796" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory_pose[6,4]" valueReference="188" description="Trajectory pose x5, phi (Table 4)" causality="parameter" variability="fixed">
      <Real start="0.0" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory_pose[6,5]" valueReference="189" description="Trajectory pose x5, theta (Table 4)" causality="parameter" variability="fixed">
      <Real start="0.0" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory_pose[6,6]" valueReference="190" description="Trajectory pose x5, psi (Table 4)" causality="parameter" variability="fixed">
      <Real start="-0.8000589291142007" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory_pose[7,1]" valueReference="191" description="Trajectory pose x6, x (Table 4)" causality="parameter" variability="fixed">
      <Real start="4.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory_pose[7,2]" valueReference="192" description="Trajectory pose x6, y (Table 4)" causality="parameter" variability="fixed">
      <Real start="-1.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory_pose[7,3]" valueReference="193" description="Trajectory pose x6, z (Table 4)" causality="parameter" variability="fixed">
      <Real start="1.796" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory_pose[7,4]" valueReference="194" description="Trajectory pose x6, phi (Table 4)" causality="parameter" variability="fixed">
      <Real start="0.0" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory_pose[7,5]" valueReference="195" description="Trajectory pose x6, theta (Table 4)" causality="parameter" variability="fixed">
      <Real start="0.0" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory_pose[7,6]" valueReference="196" description="Trajectory pose x6, psi (Table 4)" causality="parameter" variability="fixed">
      <Real start="0.20001473227855018" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory_pose[8,1]" valueReference="197" description="Trajectory pose x7, x (Table 4)" causality="parameter" variability="fixed">
      <Real start="4.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory_pose[8,2]" valueReference="198" description="Trajectory pose x7, y (Table 4)" causality="parameter" variability="fixed">
      <Real start="-1.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory_pose[8,3]" valueReference="199" description="Trajectory pose x7, z (Table 4)" causality="parameter" variability="fixed">
      <Real start="1.307" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory_pose[8,4]" valueReference="200" description="Trajectory pose x7, phi (Table 4)" causality="parameter" variability="fixed">
      <Real start="0.0" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory_pose[8,5]" valueReference="201" description="Trajectory pose x7, theta (Table 4)" causality="parameter" variability="fixed">
      <Real start="0.0" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory_pose[8,6]" valueReference="202" description="Trajectory pose x7, psi (Table 4)" causality="parameter" variability="fixed">
      <Real start="0.20001473227855018" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory_pose[9,1]" valueReference="203" description="Trajectory pose x8, x (Table 4)" causality="parameter" variability="fixed">
      <Real start="4.3" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory_pose[9,2]" valueReference="204" description="Trajectory pose x8, y (Table 4)" causality="parameter" variability="fixed">
      <Real start="-2.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory_pose[9,3]" valueReference="205" description="Trajectory pose x8, z (Table 4)" causality="parameter" variability="fixed">
      <Real start="1.307" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory_pose[9,4]" valueReference="206" description="Trajectory pose x8, phi (Table 4)" causality="parameter" variability="fixed">
      <Real start="0.0" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory_pose[9,5]" valueReference="207" description="Trajectory pose x8, theta (Table 4)" causality="parameter" variability="fixed">
      <Real start="0.0" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory_pose[9,6]" valueReference="208" description="Trajectory pose x8, psi (Table 4)" causality="parameter" variability="fixed">
      <Real start="0.20001473227855018" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory_pose[10,1]" valueReference="209" description="Trajectory pose x9, x (Table 4)" causality="parameter" variability="fixed">
      <Real start="4.3" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory_pose[10,2]" valueReference="210" description="Trajectory pose x9, y (Table 4)" causality="parameter" variability="fixed">
      <Real start="-2.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory_pose[10,3]" valueReference="211" description="Trajectory pose x9, z (Table 4)" causality="parameter" variability="fixed">
      <Real start="2.296" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory_pose[10,4]" valueReference="212" description="Trajectory pose x9, phi (Table 4)" causality="parameter" variability="fixed">
      <Real start="0.0" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory_pose[10,5]" valueReference="213" description="Trajectory pose x9, theta (Table 4)" causality="parameter" variability="fixed">
      <Real start="0.0" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory_pose[10,6]" valueReference="214" description="Trajectory pose x9, psi (Table 4)" causality="parameter" variability="fixed">
      <Real start="0.20001473227855018" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory_pose[11,1]" valueReference="215" description="Trajectory pose x10, x (Table 4)" causality="parameter" variability="fixed">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory_pose[11,2]" valueReference="216" description="Trajectory pose x10, y (Table 4)" causality="parameter" variability="fixed">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory_pose[11,3]" valueReference="217" description="Trajectory pose x10, z (Table 4)" causality="parameter" variability="fixed">
      <Real start="2.296" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory_pose[11,4]" valueReference="218" description="Trajectory pose x10, phi (Table 4)" causality="parameter" variability="fixed">
      <Real start="0.0" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory_pose[11,5]" valueReference="219" description="Trajectory pose x10, theta (Table 4)" causality="parameter" variability="fixed">
      <Real start="0.0" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory_pose[11,6]" valueReference="220" description="Trajectory pose x10, psi (Table 4)" causality="parameter" variability="fixed">
      <Real start="0.0" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory_pose[12,1]" valueReference="221" description="Trajectory pose x11, x (Table 4)" causality="parameter" variability="fixed">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory_pose[12,2]" valueReference="222" description="Trajectory pose x11, y (Table 4)" causality="parameter" variability="fixed">
      <Real start="0.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory_pose[12,3]" valueReference="223" description="Trajectory pose x11, z (Table 4)" causality="parameter" variability="fixed">
      <Real start="1.296" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory_pose[12,4]" valueReference="224" description="Trajectory pose x11, phi (Table 4)" causality="parameter" variability="fixed">
      <Real start="0.0" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory_pose[12,5]" valueReference="225" description="Trajectory pose x11, theta (Table 4)" causality="parameter" variability="fixed">
      <Real start="0.0" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory_pose[12,6]" valueReference="226" description="Trajectory pose x11, psi (Table 4)" causality="parameter" variability="fixed">
      <Real start="0.0" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="max_velocity[1]" valueReference="227" description="Velocity limit of the trajectory (Table 5) (x)" causality="parameter" variability="fixed">
      <Real start="1.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="max_velocity[2]" valueReference="228" description="Velocity limit of the trajectory (Table 5) (y)" causality="parameter" variability="fixed">
      <Real start="1.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="max_velocity[3]" valueReference="229" description="Velocity limit of the trajectory (Table 5) (z)" causality="parameter" variability="fixed">
      <Real start="1.0" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="max_velocity[4]" valueReference="230" description="Velocity limit of the trajectory (Table 5) (phi)" causality="parameter" variability="fixed">
      <Real start="1.5708" unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="max_velocity[5]" valueReference="231" description="Velocity limit of the trajectory (Table 5) (theta)" causality="parameter" variability="fixed">
      <Real start="1.5708" unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="max_velocity[6]" valueReference="232" description="Velocity limit of the trajectory (Table 5) (psi)" causality="parameter" variability="fixed">
      <Real start="1.5708" unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="max_acceleration[1]" valueReference="233" description="Acceleration limit of the trajectory (Table 5) (x)" causality="parameter" variability="fixed">
      <Real start="0.1" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="max_acceleration[2]" valueReference="234" description="Acceleration limit of the trajectory (Table 5) (y)" causality="parameter" variability="fixed">
      <Real start="0.1" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="max_acceleration[3]" valueReference="235" description="Acceleration limit of the trajectory (Table 5) (z)" causality="parameter" variability="fixed">
      <Real start="0.1" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="max_acceleration[4]" valueReference="236" description="Acceleration limit of the trajectory (Table 5) (phi)" causality="parameter" variability="fixed">
      <Real start="0.1571" unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="max_acceleration[5]" valueReference="237" description="Acceleration limit of the trajectory (Table 5) (theta)" causality="parameter" variability="fixed">
      <Real start="0.1571" unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="max_acceleration[6]" valueReference="238" description="Acceleration limit of the trajectory (Table 5) (psi)" causality="parameter" variability="fixed">
      <Real start="0.1571" unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory_duration" valueReference="239" description="Time at which the trajectory reaches its last pose" causality="calculatedParameter" variability="fixed">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="arrival_time[1]" valueReference="240" description="Time at which the trajectory reaches pose x_(i-1) (arrival_time[4] is x3)" causality="calculatedParameter" variability="fixed">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="arrival_time[2]" valueReference="241" description="Time at which the trajectory reaches pose x_(i-1) (arrival_time[4] is x3)" causality="calculatedParameter" variability="fixed">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="arrival_time[3]" valueReference="242" description="Time at which the trajectory reaches pose x_(i-1) (arrival_time[4] is x3)" causality="calculatedParameter" variability="fixed">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="arrival_time[4]" valueReference="243" description="Time at which the trajectory reaches pose x_(i-1) (arrival_time[4] is x3)" causality="calculatedParameter" variability="fixed">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="arrival_time[5]" valueReference="244" description="Time at which the trajectory reaches pose x_(i-1) (arrival_time[4] is x3)" causality="calculatedParameter" variability="fixed">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="arrival_time[6]" valueReference="245" description="Time at which the trajectory reaches pose x_(i-1) (arrival_time[4] is x3)" causality="calculatedParameter" variability="fixed">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="arrival_time[7]" valueReference="246" description="Time at which the trajectory reaches pose x_(i-1) (arrival_time[4] is x3)" causality="calculatedParameter" variability="fixed">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="arrival_time[8]" valueReference="247" description="Time at which the trajectory reaches pose x_(i-1) (arrival_time[4] is x3)" causality="calculatedParameter" variability="fixed">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="arrival_time[9]" valueReference="248" description="Time at which the trajectory reaches pose x_(i-1) (arrival_time[4] is x3)" causality="calculatedParameter" variability="fixed">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="arrival_time[10]" valueReference="249" description="Time at which the trajectory reaches pose x_(i-1) (arrival_time[4] is x3)" causality="calculatedParameter" variability="fixed">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="arrival_time[11]" valueReference="250" description="Time at which the trajectory reaches pose x_(i-1) (arrival_time[4] is x3)" causality="calculatedParameter" variability="fixed">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="arrival_time[12]" valueReference="251" description="Time at which the trajectory reaches pose x_(i-1) (arrival_time[4] is x3)" causality="calculatedParameter" variability="fixed">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="torque[1]" valueReference="252" description="Motor torque command, positive when winding the cable in" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="torque[2]" valueReference="253" description="Motor torque command, positive when winding the cable in" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="torque[3]" valueReference="254" description="Motor torque command, positive when winding the cable in" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="torque[4]" valueReference="255" description="Motor torque command, positive when winding the cable in" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="torque[5]" valueReference="256" description="Motor torque command, positive when winding the cable in" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="torque[6]" valueReference="257" description="Motor torque command, positive when winding the cable in" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="torque[7]" valueReference="258" description="Motor torque command, positive when winding the cable in" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="torque[8]" valueReference="259" description="Motor torque command, positive when winding the cable in" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tension_command[1]" valueReference="260" description="Cable tensions from the tension distribution" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tension_command[2]" valueReference="261" description="Cable tensions from the tension distribution" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tension_command[3]" valueReference="262" description="Cable tensions from the tension distribution" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tension_command[4]" valueReference="263" description="Cable tensions from the tension distribution" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tension_command[5]" valueReference="264" description="Cable tensions from the tension distribution" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tension_command[6]" valueReference="265" description="Cable tensions from the tension distribution" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tension_command[7]" valueReference="266" description="Cable tensions from the tension distribution" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tension_command[8]" valueReference="267" description="Cable tensions from the tension distribution" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="pose_desired[1]" valueReference="268" description="Desired pose x_d (x)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="pose_desired[2]" valueReference="269" description="Desired pose x_d (y)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="pose_desired[3]" valueReference="270" description="Desired pose x_d (z)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="pose_desired[4]" valueReference="271" description="Desired pose x_d (phi)" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="pose_desired[5]" valueReference="272" description="Desired pose x_d (theta)" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="pose_desired[6]" valueReference="273" description="Desired pose x_d (psi)" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="velocity_desired[1]" valueReference="274" description="Desired pose rate (x)" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="velocity_desired[2]" valueReference="275" description="Desired pose rate (y)" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="velocity_desired[3]" valueReference="276" description="Desired pose rate (z)" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="velocity_desired[4]" valueReference="277" description="Desired pose rate (phi)" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="velocity_desired[5]" valueReference="278" description="Desired pose rate (theta)" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="velocity_desired[6]" valueReference="279" description="Desired pose rate (psi)" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="tracking_error[1]" valueReference="280" description="Tracking error e = x - x_d (x)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracking_error[2]" valueReference="281" description="Tracking error e = x - x_d (y)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracking_error[3]" valueReference="282" description="Tracking error e = x - x_d (z)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracking_error[4]" valueReference="283" description="Tracking error e = x - x_d (phi)" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="tracking_error[5]" valueReference="284" description="Tracking error e = x - x_d (theta)" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="tracking_error[6]" valueReference="285" description="Tracking error e = x - x_d (psi)" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="sliding_variable[1]" valueReference="286" description="Sliding variable: s = e + beta |e_dot|^gamma sign(e_dot) (law 0), s = e_dot + smc_lambda e (law 2), 0 (law 1) (x)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="sliding_variable[2]" valueReference="287" description="Sliding variable: s = e + beta |e_dot|^gamma sign(e_dot) (law 0), s = e_dot + smc_lambda e (law 2), 0 (law 1) (y)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="sliding_variable[3]" valueReference="288" description="Sliding variable: s = e + beta |e_dot|^gamma sign(e_dot) (law 0), s = e_dot + smc_lambda e (law 2), 0 (law 1) (z)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="sliding_variable[4]" valueReference="289" description="Sliding variable: s = e + beta |e_dot|^gamma sign(e_dot) (law 0), s = e_dot + smc_lambda e (law 2), 0 (law 1) (phi)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="sliding_variable[5]" valueReference="290" description="Sliding variable: s = e + beta |e_dot|^gamma sign(e_dot) (law 0), s = e_dot + smc_lambda e (law 2), 0 (law 1) (theta)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="sliding_variable[6]" valueReference="291" description="Sliding variable: s = e + beta |e_dot|^gamma sign(e_dot) (law 0), s = e_dot + smc_lambda e (law 2), 0 (law 1) (psi)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="chi_hat[1]" valueReference="292" description="Parameter estimate (XX)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="chi_hat[2]" valueReference="293" description="Parameter estimate (XY)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="chi_hat[3]" valueReference="294" description="Parameter estimate (XZ)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="chi_hat[4]" valueReference="295" description="Parameter estimate (YY)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="chi_hat[5]" valueReference="296" description="Parameter estimate (YZ)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="chi_hat[6]" valueReference="297" description="Parameter estimate (ZZ)" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="chi_hat[7]" valueReference="298" description="Parameter estimate (MX)" causality="output" variability="continuous">
      <Real unit="kg.m"/>
    </ScalarVariable>
    <ScalarVariable name="chi_hat[8]" valueReference="299" description="Parameter estimate (MY)" causality="output" variability="continuous">
      <Real unit="kg.m"/>
    </ScalarVariable>
    <ScalarVariable name="chi_hat[9]" valueReference="300" description="Parameter estimate (MZ)" causality="output" variability="continuous">
      <Real unit="kg.m"/>
    </ScalarVariable>
    <ScalarVariable name="chi_hat[10]" valueReference="301" description="Parameter estimate (M)" causality="output" variability="continuous">
      <Real unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="chi_hat[11]" valueReference="302" description="Parameter estimate (Ia[1])" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="chi_hat[12]" valueReference="303" description="Parameter estimate (Ia[2])" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="chi_hat[13]" valueReference="304" description="Parameter estimate (Ia[3])" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="chi_hat[14]" valueReference="305" description="Parameter estimate (Ia[4])" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="chi_hat[15]" valueReference="306" description="Parameter estimate (Ia[5])" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="chi_hat[16]" valueReference="307" description="Parameter estimate (Ia[6])" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="chi_hat[17]" valueReference="308" description="Parameter estimate (Ia[7])" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="chi_hat[18]" valueReference="309" description="Parameter estimate (Ia[8])" causality="output" variability="continuous">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <ScalarVariable name="chi_hat[19]" valueReference="310" description="Parameter estimate (Fv[1])" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="chi_hat[20]" valueReference="311" description="Parameter estimate (Fv[2])" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="chi_hat[21]" valueReference="312" description="Parameter estimate (Fv[3])" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="chi_hat[22]" valueReference="313" description="Parameter estimate (Fv[4])" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="chi_hat[23]" valueReference="314" description="Parameter estimate (Fv[5])" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="chi_hat[24]" valueReference="315" description="Parameter estimate (Fv[6])" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="chi_hat[25]" valueReference="316" description="Parameter estimate (Fv[7])" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="chi_hat[26]" valueReference="317" description="Parameter estimate (Fv[8])" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <ScalarVariable name="chi_hat[27]" valueReference="318" description="Parameter estimate (Fc[1])" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="chi_hat[28]" valueReference="319" description="Parameter estimate (Fc[2])" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="chi_hat[29]" valueReference="320" description="Parameter estimate (Fc[3])" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="chi_hat[30]" valueReference="321" description="Parameter estimate (Fc[4])" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="chi_hat[31]" valueReference="322" description="Parameter estimate (Fc[5])" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="chi_hat[32]" valueReference="323" description="Parameter estimate (Fc[6])" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="chi_hat[33]" valueReference="324" description="Parameter estimate (Fc[7])" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="chi_hat[34]" valueReference="325" description="Parameter estimate (Fc[8])" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tension_status" valueReference="326" description="Tension distribution: 0 feasible, 1 saturated inside the limits, 2 singular pose or invalid wrench" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="wrench_residual" valueReference="327" description="Norm of the platform wrench the saturated tensions miss [N, N.m] (0 when feasible)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="feedback" valueReference="328" description="What the pose and rate of the control law come from: 0 = the pose and velocity inputs (default); 1 = the winch encoders, winch_angle and winch_speed, through forward kinematics (see forward_kinematics_status)" causality="parameter" variability="fixed">
      <Integer start="0"/>
    </ScalarVariable>
    <ScalarVariable name="stretch_compensation" valueReference="329" description="With feedback = 1, for elastic cables: lengthen each cable by the stretch the model part of the law implies, l = r q (1 + t / EA) with t the tensions that carry the estimated platform along the desired trajectory (not the tension command, whose feedback part would close a loop through the gains). On rigid cables it biases the pose by a stretch they do not have (docs/model.md, encoder feedback)" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="EA[1]" valueReference="330" description="The controller's model of the cables' axial stiffness (tension per unit strain), for stretch_compensation" causality="parameter" variability="fixed">
      <Real start="820510.0" unit="N" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="EA[2]" valueReference="331" description="The controller's model of the cables' axial stiffness (tension per unit strain), for stretch_compensation" causality="parameter" variability="fixed">
      <Real start="820510.0" unit="N" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="EA[3]" valueReference="332" description="The controller's model of the cables' axial stiffness (tension per unit strain), for stretch_compensation" causality="parameter" variability="fixed">
      <Real start="820510.0" unit="N" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="EA[4]" valueReference="333" description="The controller's model of the cables' axial stiffness (tension per unit strain), for stretch_compensation" causality="parameter" variability="fixed">
      <Real start="820510.0" unit="N" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="EA[5]" valueReference="334" description="The controller's model of the cables' axial stiffness (tension per unit strain), for stretch_compensation" causality="parameter" variability="fixed">
      <Real start="820510.0" unit="N" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="EA[6]" valueReference="335" description="The controller's model of the cables' axial stiffness (tension per unit strain), for stretch_compensation" causality="parameter" variability="fixed">
      <Real start="820510.0" unit="N" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="EA[7]" valueReference="336" description="The controller's model of the cables' axial stiffness (tension per unit strain), for stretch_compensation" causality="parameter" variability="fixed">
      <Real start="820510.0" unit="N" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="EA[8]" valueReference="337" description="The controller's model of the cables' axial stiffness (tension per unit strain), for stretch_compensation" causality="parameter" variability="fixed">
      <Real start="820510.0" unit="N" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="winch_angle[1]" valueReference="338" description="Measured winch angle q, r q the cable length out of the drum (read with feedback = 1)" causality="input" variability="continuous">
      <Real start="468.520373353" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="winch_angle[2]" valueReference="339" description="Measured winch angle q, r q the cable length out of the drum (read with feedback = 1)" causality="input" variability="continuous">
      <Real start="441.589980205" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="winch_angle[3]" valueReference="340" description="Measured winch angle q, r q the cable length out of the drum (read with feedback = 1)" causality="input" variability="continuous">
      <Real start="460.010984303" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="winch_angle[4]" valueReference="341" description="Measured winch angle q, r q the cable length out of the drum (read with feedback = 1)" causality="input" variability="continuous">
      <Real start="450.447494371" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="winch_angle[5]" valueReference="342" description="Measured winch angle q, r q the cable length out of the drum (read with feedback = 1)" causality="input" variability="continuous">
      <Real start="468.520373353" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="winch_angle[6]" valueReference="343" description="Measured winch angle q, r q the cable length out of the drum (read with feedback = 1)" causality="input" variability="continuous">
      <Real start="441.589980205" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="winch_angle[7]" valueReference="344" description="Measured winch angle q, r q the cable length out of the drum (read with feedback = 1)" causality="input" variability="continuous">
      <Real start="460.010984303" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="winch_angle[8]" valueReference="345" description="Measured winch angle q, r q the cable length out of the drum (read with feedback = 1)" causality="input" variability="continuous">
      <Real start="450.447494371" unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="winch_speed[1]" valueReference="346" description="Measured winch speed q_dot (read with feedback = 1)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="winch_speed[2]" valueReference="347" description="Measured winch speed q_dot (read with feedback = 1)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="winch_speed[3]" valueReference="348" description="Measured winch speed q_dot (read with feedback = 1)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="winch_speed[4]" valueReference="349" description="Measured winch speed q_dot (read with feedback = 1)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="winch_speed[5]" valueReference="350" description="Measured winch speed q_dot (read with feedback = 1)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="winch_speed[6]" valueReference="351" description="Measured winch speed q_dot (read with feedback = 1)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="winch_speed[7]" valueReference="352" description="Measured winch speed q_dot (read with feedback = 1)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="winch_speed[8]" valueReference="353" description="Measured winch speed q_dot (read with feedback = 1)" causality="input" variability="continuous">
      <Real start="0.0" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="pose_feedback[1]" valueReference="354" description="The pose the control law uses: the pose input (feedback = 0) or the forward kinematics of the winch angles (feedback = 1) (x)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="pose_feedback[2]" valueReference="355" description="The pose the control law uses: the pose input (feedback = 0) or the forward kinematics of the winch angles (feedback = 1) (y)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="pose_feedback[3]" valueReference="356" description="The pose the control law uses: the pose input (feedback = 0) or the forward kinematics of the winch angles (feedback = 1) (z)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="pose_feedback[4]" valueReference="357" description="The pose the control law uses: the pose input (feedback = 0) or the forward kinematics of the winch angles (feedback = 1) (phi)" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="pose_feedback[5]" valueReference="358" description="The pose the control law uses: the pose input (feedback = 0) or the forward kinematics of the winch angles (feedback = 1) (theta)" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="pose_feedback[6]" valueReference="359" description="The pose the control law uses: the pose input (feedback = 0) or the forward kinematics of the winch angles (feedback = 1) (psi)" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="velocity_feedback[1]" valueReference="360" description="The pose rate the control law uses: the velocity input (feedback = 0) or the least-squares solution of r q_dot = J x_dot (feedback = 1) (x)" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="velocity_feedback[2]" valueReference="361" description="The pose rate the control law uses: the velocity input (feedback = 0) or the least-squares solution of r q_dot = J x_dot (feedback = 1) (y)" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="velocity_feedback[3]" valueReference="362" description="The pose rate the control law uses: the velocity input (feedback = 0) or the least-squares solution of r q_dot = J x_dot (feedback = 1) (z)" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="velocity_feedback[4]" valueReference="363" description="The pose rate the control law uses: the velocity input (feedback = 0) or the least-squares solution of r q_dot = J x_dot (feedback = 1) (phi)" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="velocity_feedback[5]" valueReference="364" description="The pose rate the control law uses: the velocity input (feedback = 0) or the least-squares solution of r q_dot = J x_dot (feedback = 1) (theta)" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="velocity_feedback[6]" valueReference="365" description="The pose rate the control law uses: the velocity input (feedback = 0) or the least-squares solution of r q_dot = J x_dot (feedback = 1) (psi)" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="forward_kinematics_status" valueReference="366" description="Forward kinematics of the winch angles: 0 converged (or feedback = 0), 1 no convergence, 2 pose outside the workspace, 3 no pose fits the cable lengths within 0.1 m, 4 a winch input not finite or a cable length &lt;= 0 (1-4: the step is refused)" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="forward_kinematics_residual" valueReference="367" description="Largest difference between a cable length from the encoders and that of the pose found: round-off for rigid cables, the stretch no pose explains for elastic ones (0 with feedback = 0)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="forward_kinematics_iterations" valueReference="368" description="Iterations of the forward kinematics at this update (0 with feedback = 0)" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="law" valueReference="369" description="Control law: 0 = adaptive NTSM (default; beta ... Lambda); 1 = computed torque with PID on the model chi_hat_start (Kp, Ki, Kd); 2 = classical sliding mode, s = e_dot + smc_lambda e, u = -smc_gain sat(s / boundary_layer), on the model chi_hat_start; laws 1 and 2 do not adapt chi_hat" causality="parameter" variability="fixed">
      <Integer start="0"/>
    </ScalarVariable>
    <ScalarVariable name="Kp[1]" valueReference="370" description="Computed torque (law 1): proportional gain Kp &gt; 0 [1/s2], v = x_d_ddot - Kd e_dot - Kp e - Ki int(e) (x)" causality="parameter" variability="tunable">
      <Real start="2700.0"/>
    </ScalarVariable>
    <ScalarVariable name="Kp[2]" valueReference="371" description="Computed torque (law 1): proportional gain Kp &gt; 0 [1/s2], v = x_d_ddot - Kd e_dot - Kp e - Ki int(e) (y)" causality="parameter" variability="tunable">
      <Real start="2700.0"/>
    </ScalarVariable>
    <ScalarVariable name="Kp[3]" valueReference="372" description="Computed torque (law 1): proportional gain Kp &gt; 0 [1/s2], v = x_d_ddot - Kd e_dot - Kp e - Ki int(e) (z)" causality="parameter" variability="tunable">
      <Real start="2700.0"/>
    </ScalarVariable>
    <ScalarVariable name="Kp[4]" valueReference="373" description="Computed torque (law 1): proportional gain Kp &gt; 0 [1/s2], v = x_d_ddot - Kd e_dot - Kp e - Ki int(e) (phi)" causality="parameter" variability="tunable">
      <Real start="2700.0"/>
    </ScalarVariable>
    <ScalarVariable name="Kp[5]" valueReference="374" description="Computed torque (law 1): proportional gain Kp &gt; 0 [1/s2], v = x_d_ddot - Kd e_dot - Kp e - Ki int(e) (theta)" causality="parameter" variability="tunable">
      <Real start="2700.0"/>
    </ScalarVariable>
    <ScalarVariable name="Kp[6]" valueReference="375" description="Computed torque (law 1): proportional gain Kp &gt; 0 [1/s2], v = x_d_ddot - Kd e_dot - Kp e - Ki int(e) (psi)" causality="parameter" variability="tunable">
      <Real start="2700.0"/>
    </ScalarVariable>
    <ScalarVariable name="Ki[1]" valueReference="376" description="Computed torque (law 1): integral gain 0 &lt;= Ki &lt; Kd Kp [1/s3] (x)" causality="parameter" variability="tunable">
      <Real start="27000.0"/>
    </ScalarVariable>
    <ScalarVariable name="Ki[2]" valueReference="377" description="Computed torque (law 1): integral gain 0 &lt;= Ki &lt; Kd Kp [1/s3] (y)" causality="parameter" variability="tunable">
      <Real start="27000.0"/>
    </ScalarVariable>
    <ScalarVariable name="Ki[3]" valueReference="378" description="Computed torque (law 1): integral gain 0 &lt;= Ki &lt; Kd Kp [1/s3] (z)" causality="parameter" variability="tunable">
      <Real start="27000.0"/>
    </ScalarVariable>
    <ScalarVariable name="Ki[4]" valueReference="379" description="Computed torque (law 1): integral gain 0 &lt;= Ki &lt; Kd Kp [1/s3] (phi)" causality="parameter" variability="tunable">
      <Real start="27000.0"/>
    </ScalarVariable>
    <ScalarVariable name="Ki[5]" valueReference="380" description="Computed torque (law 1): integral gain 0 &lt;= Ki &lt; Kd Kp [1/s3] (theta)" causality="parameter" variability="tunable">
      <Real start="27000.0"/>
    </ScalarVariable>
    <ScalarVariable name="Ki[6]" valueReference="381" description="Computed torque (law 1): integral gain 0 &lt;= Ki &lt; Kd Kp [1/s3] (psi)" causality="parameter" variability="tunable">
      <Real start="27000.0"/>
    </ScalarVariable>
    <ScalarVariable name="Kd[1]" valueReference="382" description="Computed torque (law 1): derivative gain Kd &gt; 0 [1/s] (x)" causality="parameter" variability="tunable">
      <Real start="90.0"/>
    </ScalarVariable>
    <ScalarVariable name="Kd[2]" valueReference="383" description="Computed torque (law 1): derivative gain Kd &gt; 0 [1/s] (y)" causality="parameter" variability="tunable">
      <Real start="90.0"/>
    </ScalarVariable>
    <ScalarVariable name="Kd[3]" valueReference="384" description="Computed torque (law 1): derivative gain Kd &gt; 0 [1/s] (z)" causality="parameter" variability="tunable">
      <Real start="90.0"/>
    </ScalarVariable>
    <ScalarVariable name="Kd[4]" valueReference="385" description="Computed torque (law 1): derivative gain Kd &gt; 0 [1/s] (phi)" causality="parameter" variability="tunable">
      <Real start="90.0"/>
    </ScalarVariable>
    <ScalarVariable name="Kd[5]" valueReference="386" description="Computed torque (law 1): derivative gain Kd &gt; 0 [1/s] (theta)" causality="parameter" variability="tunable">
      <Real start="90.0"/>
    </ScalarVariable>
    <ScalarVariable name="Kd[6]" valueReference="387" description="Computed torque (law 1): derivative gain Kd &gt; 0 [1/s] (psi)" causality="parameter" variability="tunable">
      <Real start="90.0"/>
    </ScalarVariable>
    <ScalarVariable name="smc_lambda[1]" valueReference="388" description="Sliding mode (law 2): slope lambda &gt; 0 of the surface s = e_dot + lambda e [1/s] (x)" causality="parameter" variability="tunable">
      <Real start="30.0"/>
    </ScalarVariable>
    <ScalarVariable name="smc_lambda[2]" valueReference="389" description="Sliding mode (law 2): slope lambda &gt; 0 of the surface s = e_dot + lambda e [1/s] (y)" causality="parameter" variability="tunable">
      <Real start="30.0"/>
    </ScalarVariable>
    <ScalarVariable name="smc_lambda[3]" valueReference="390" description="Sliding mode (law 2): slope lambda &gt; 0 of the surface s = e_dot + lambda e [1/s] (z)" causality="parameter" variability="tunable">
      <Real start="30.0"/>
    </ScalarVariable>
    <ScalarVariable name="smc_lambda[4]" valueReference="391" description="Sliding mode (law 2): slope lambda &gt; 0 of the surface s = e_dot + lambda e [1/s] (phi)" causality="parameter" variability="tunable">
      <Real start="30.0"/>
    </ScalarVariable>
    <ScalarVariable name="smc_lambda[5]" valueReference="392" description="Sliding mode (law 2): slope lambda &gt; 0 of the surface s = e_dot + lambda e [1/s] (theta)" causality="parameter" variability="tunable">
      <Real start="30.0"/>
    </ScalarVariable>
    <ScalarVariable name="smc_lambda[6]" valueReference="393" description="Sliding mode (law 2): slope lambda &gt; 0 of the surface s = e_dot + lambda e [1/s] (psi)" causality="parameter" variability="tunable">
      <Real start="30.0"/>
    </ScalarVariable>
    <ScalarVariable name="smc_gain[1]" valueReference="394" description="Sliding mode (law 2): switching gain k &gt;= 0 of u = -k sat(s / boundary_layer) (x)" causality="parameter" variability="tunable">
      <Real start="2000.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="smc_gain[2]" valueReference="395" description="Sliding mode (law 2): switching gain k &gt;= 0 of u = -k sat(s / boundary_layer) (y)" causality="parameter" variability="tunable">
      <Real start="2000.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="smc_gain[3]" valueReference="396" description="Sliding mode (law 2): switching gain k &gt;= 0 of u = -k sat(s / boundary_layer) (z)" causality="parameter" variability="tunable">
      <Real start="3000.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="smc_gain[4]" valueReference="397" description="Sliding mode (law 2): switching gain k &gt;= 0 of u = -k sat(s / boundary_layer) (phi)" causality="parameter" variability="tunable">
      <Real start="3000.0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="smc_gain[5]" valueReference="398" description="Sliding mode (law 2): switching gain k &gt;= 0 of u = -k sat(s / boundary_layer) (theta)" causality="parameter" variability="tunable">
      <Real start="3000.0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="smc_gain[6]" valueReference="399" description="Sliding mode (law 2): switching gain k &gt;= 0 of u = -k sat(s / boundary_layer) (psi)" causality="parameter" variability="tunable">
      <Real start="2000.0" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="boundary_layer[1]" valueReference="400" description="Sliding mode (law 2): boundary layer half width phi &gt; 0 in s, where the switching term is linear (x)" causality="parameter" variability="tunable">
      <Real start="0.1" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="boundary_layer[2]" valueReference="401" description="Sliding mode (law 2): boundary layer half width phi &gt; 0 in s, where the switching term is linear (y)" causality="parameter" variability="tunable">
      <Real start="0.1" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="boundary_layer[3]" valueReference="402" description="Sliding mode (law 2): boundary layer half width phi &gt; 0 in s, where the switching term is linear (z)" causality="parameter" variability="tunable">
      <Real start="0.1" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="boundary_layer[4]" valueReference="403" description="Sliding mode (law 2): boundary layer half width phi &gt; 0 in s, where the switching term is linear (phi)" causality="parameter" variability="tunable">
      <Real start="0.1" unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="boundary_layer[5]" valueReference="404" description="Sliding mode (law 2): boundary layer half width phi &gt; 0 in s, where the switching term is linear (theta)" causality="parameter" variability="tunable">
      <Real start="0.1" unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="boundary_layer[6]" valueReference="405" description="Sliding mode (law 2): boundary layer half width phi &gt; 0 in s, where the switching term is linear (psi)" causality="parameter" variability="tunable">
      <Real start="0.1" unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="253" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="254" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="255" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="256" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="257" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="258" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="259" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="260" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="261" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="262" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="263" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="264" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="265" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="266" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="267" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="268" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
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
      <Unknown index="281" dependencies="1 339 340 341 342 343 344 345 346" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="282" dependencies="2 339 340 341 342 343 344 345 346" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="283" dependencies="3 339 340 341 342 343 344 345 346" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="284" dependencies="4 339 340 341 342 343 344 345 346" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="285" dependencies="5 339 340 341 342 343 344 345 346" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="286" dependencies="6 339 340 341 342 343 344 345 346" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="287" dependencies="1 7 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="288" dependencies="2 8 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="289" dependencies="3 9 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="290" dependencies="4 10 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="291" dependencies="5 11 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="292" dependencies="6 12 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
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
      <Unknown index="327" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="328" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="355" dependencies="1 339 340 341 342 343 344 345 346" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="356" dependencies="2 339 340 341 342 343 344 345 346" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="357" dependencies="3 339 340 341 342 343 344 345 346" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="358" dependencies="4 339 340 341 342 343 344 345 346" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="359" dependencies="5 339 340 341 342 343 344 345 346" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="360" dependencies="6 339 340 341 342 343 344 345 346" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="361" dependencies="7 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="362" dependencies="8 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="363" dependencies="9 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="364" dependencies="10 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="365" dependencies="11 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="366" dependencies="12 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="367" dependencies="339 340 341 342 343 344 345 346" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="368" dependencies="339 340 341 342 343 344 345 346" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="369" dependencies="339 340 341 342 343 344 345 346" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="240" dependencies="156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="241" dependencies="156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="242" dependencies="156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="243" dependencies="156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="244" dependencies="156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="245" dependencies="156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="246" dependencies="156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="247" dependencies="156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="248" dependencies="156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="249" dependencies="156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="250" dependencies="156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="251" dependencies="156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="252" dependencies="156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="253" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="254" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="255" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="256" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="257" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="258" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="259" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="260" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="261" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="262" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="263" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="264" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="265" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="266" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="267" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="268" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="269" dependencies="156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="270" dependencies="156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="271" dependencies="156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="272" dependencies="156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="273" dependencies="156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="274" dependencies="156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="275" dependencies="156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="276" dependencies="156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="277" dependencies="156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="278" dependencies="156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="279" dependencies="156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="280" dependencies="156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="281" dependencies="1 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="282" dependencies="2 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="283" dependencies="3 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="284" dependencies="4 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="285" dependencies="5 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="286" dependencies="6 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="287" dependencies="1 7 13 14 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 370 389 390 391 392 393 394" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="288" dependencies="2 8 13 14 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 370 389 390 391 392 393 394" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="289" dependencies="3 9 13 14 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 370 389 390 391 392 393 394" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="290" dependencies="4 10 13 14 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 370 389 390 391 392 393 394" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="291" dependencies="5 11 13 14 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 370 389 390 391 392 393 394" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="292" dependencies="6 12 13 14 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 370 389 390 391 392 393 394" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="293" dependencies="62" dependenciesKind="dependent"/>
      <Unknown index="294" dependencies="63" dependenciesKind="dependent"/>
      <Unknown index="295" dependencies="64" dependenciesKind="dependent"/>
      <Unknown index="296" dependencies="65" dependenciesKind="dependent"/>
      <Unknown index="297" dependencies="66" dependenciesKind="dependent"/>
      <Unknown index="298" dependencies="67" dependenciesKind="dependent"/>
      <Unknown index="299" dependencies="68" dependenciesKind="dependent"/>
      <Unknown index="300" dependencies="69" dependenciesKind="dependent"/>
      <Unknown index="301" dependencies="70" dependenciesKind="dependent"/>
      <Unknown index="302" dependencies="71" dependenciesKind="dependent"/>
      <Unknown index="303" dependencies="72" dependenciesKind="dependent"/>
      <Unknown index="304" dependencies="73" dependenciesKind="dependent"/>
      <Unknown index="305" dependencies="74" dependenciesKind="dependent"/>
      <Unknown index="306" dependencies="75" dependenciesKind="dependent"/>
      <Unknown index="307" dependencies="76" dependenciesKind="dependent"/>
      <Unknown index="308" dependencies="77" dependenciesKind="dependent"/>
      <Unknown index="309" dependencies="78" dependenciesKind="dependent"/>
      <Unknown index="310" dependencies="79" dependenciesKind="dependent"/>
      <Unknown index="311" dependencies="80" dependenciesKind="dependent"/>
      <Unknown index="312" dependencies="81" dependenciesKind="dependent"/>
      <Unknown index="313" dependencies="82" dependenciesKind="dependent"/>
      <Unknown index="314" dependencies="83" dependenciesKind="dependent"/>
      <Unknown index="315" dependencies="84" dependenciesKind="dependent"/>
      <Unknown index="316" dependencies="85" dependenciesKind="dependent"/>
      <Unknown index="317" dependencies="86" dependenciesKind="dependent"/>
      <Unknown index="318" dependencies="87" dependenciesKind="dependent"/>
      <Unknown index="319" dependencies="88" dependenciesKind="dependent"/>
      <Unknown index="320" dependencies="89" dependenciesKind="dependent"/>
      <Unknown index="321" dependencies="90" dependenciesKind="dependent"/>
      <Unknown index="322" dependencies="91" dependenciesKind="dependent"/>
      <Unknown index="323" dependencies="92" dependenciesKind="dependent"/>
      <Unknown index="324" dependencies="93" dependenciesKind="dependent"/>
      <Unknown index="325" dependencies="94" dependenciesKind="dependent"/>
      <Unknown index="326" dependencies="95" dependenciesKind="dependent"/>
      <Unknown index="327" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="328" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="355" dependencies="1 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="356" dependencies="2 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="357" dependencies="3 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="358" dependencies="4 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="359" dependencies="5 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="360" dependencies="6 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="361" dependencies="7 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="362" dependencies="8 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="363" dependencies="9 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="364" dependencies="10 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="365" dependencies="11 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="366" dependencies="12 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="367" dependencies="62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="368" dependencies="62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="369" dependencies="62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
