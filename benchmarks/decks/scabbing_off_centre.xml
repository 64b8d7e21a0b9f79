<!--
  Rebalancing deck (scripts/run-benchmarks, "rebalancing"): inputs/scabbing.xml with the impulse
  moved from mid-span to a third of the span (x = 0.13 to 0.15 m), so the fragments and their
  contact pile up left of mid-span: on 2 ranks, whose coordinate bisection cuts the beam at
  mid-span, one rank's link pass and contact both grow as the run goes, and a cut moved left
  hands contact to the other. The benchmark runs it as it is and with Rebalancing on.
-->
<ParameterList name="fracsim">
  <ParameterList name="Geometry">
    <Parameter name="Type" type="string" value="Voronoi"/>
    <Parameter name="Thickness" type="double" value="0.1"/>
    <ParameterList name="Voronoi">
      <Parameter name="Domain" type="Array(double)" value="{0.0, 0.0, 0.4, 0.1}"/>
      <Parameter name="Cell Size" type="double" value="0.002"/>
      <Parameter name="Seed" type="int" value="1"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Material">
    <Parameter name="Young's Modulus" type="double" value="3.0e10"/>
    <Parameter name="Shear Modulus" type="double" value="1.25e10"/>
    <Parameter name="Density" type="double" value="2400.0"/>
  </ParameterList>
  <ParameterList name="Fracture">
    <Parameter name="Enabled" type="bool" value="true"/>
    <Parameter name="Critical Strain Mean" type="double" value="1.0e-4"/>
    <Parameter name="Critical Strain Std Dev" type="double" value="2.0e-5"/>
    <Parameter name="Critical Rotation Mean" type="double" value="1.0e-3"/>
    <Parameter name="Critical Rotation Std Dev" type="double" value="2.0e-4"/>
    <Parameter name="Seed" type="int" value="1"/>
  </ParameterList>
  <ParameterList name="Contact">
    <Parameter name="Enabled" type="bool" value="true"/>
  </ParameterList>
  <ParameterList name="Boundary Conditions">
    <ParameterList name="left support">
      <Parameter name="Region" type="Array(double)" value="{0.0, 0.0, 0.006, 0.004}"/>
      <Parameter name="Dofs" type="string" value="u v"/>
    </ParameterList>
    <ParameterList name="right support">
      <Parameter name="Region" type="Array(double)" value="{0.394, 0.0, 0.4, 0.004}"/>
      <Parameter name="Dofs" type="string" value="v"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Loads">
    <ParameterList name="impulse">
      <Parameter name="Region" type="Array(double)" value="{0.13, 0.098, 0.15, 0.1}"/>
      <Parameter name="Total Force" type="Array(double)" value="{0.0, -3.0e4, 0.0}"/>
      <ParameterList name="Time Function">
        <Parameter name="Type" type="string" value="Table"/>
        <Parameter name="Times" type="Array(double)" value="{0.0, 5.0e-6, 1.0e-5}"/>
        <Parameter name="Values" type="Array(double)" value="{0.0, 1.0, 0.0}"/>
      </ParameterList>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Time Integrator">
    <Parameter name="Type" type="string" value="Central Difference"/>
    <Parameter name="Time Step" type="double" value="1.0e-7"/>
    <Parameter name="Final Time" type="double" value="1.0e-3"/>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Directory" type="string" value="results/scabbing_off_centre"/>
    <Parameter name="Interval" type="int" value="100"/>
    <!-- the cell at the middle of the bottom face, under the impact: it scabs off -->
    <Parameter name="Tracked Points" type="Array(double)" value="{0.2, 0.0}"/>
    <Parameter name="Snapshot Times" type="Array(double)" value="{3.5e-4, 5.0e-4, 1.0e-3}"/>
    <Parameter name="Picture Magnification" type="double" value="10.0"/>
  </ParameterList>
</ParameterList>
