<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Oscillator" guid="{5f0e2a8e-6c1b-4c57-9a43-0a1d2c3b4e01}" description="Damped mass-spring oscillator driven by an input force" author="cogiro-fmi" version="0.1.0" license="MIT OR Apache-2.0" generationTool="fmi2-export 0.1.0" generationDateAndTime="2026-01-01T00:00:00Z" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="oscillator" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232"/>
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
  <DefaultExperiment startTime="0.0" stopTime="10.0" stepSize="0.01"/>
  <ModelVariables>
    <ScalarVariable name="F" valueReference="0" description="External force" causality="input" variability="continuous">
      <Real start="0.0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="m" valueReference="1" description="Mass" causality="parameter" variability="fixed">
      <Real start="1.0" unit="kg" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="k" valueReference="2" description="Stiffness" causality="parameter" variability="tunable">
      <Real start="4.0" unit="N/m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="d" valueReference="3" description="Damping" causality="parameter" variability="fixed">
      <Real start="0.2" unit="N.s/m" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="x0" valueReference="4" description="Initial position" causality="parameter" variability="fixed">
      <Real start="1.0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="x" valueReference="5" description="Position" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="v" valueReference="6" description="Velocity" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="a" valueReference="7" description="Acceleration" causality="output" variability="continuous">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="omega0" valueReference="8" description="Undamped natural angular frequency" causality="calculatedParameter" variability="fixed">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="6" dependencies=""/>
      <Unknown index="7" dependencies=""/>
      <Unknown index="8" dependencies="1" dependenciesKind="dependent"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="6"/>
      <Unknown index="7"/>
      <Unknown index="8"/>
      <Unknown index="9"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
