<!--
  Benchmark deck (scripts/run-benchmarks, whole-program explicit runs): a regular triangular
  lattice of 100 x 100 = 10000 nodes at 2 mm spacing, central differences
  with fracture checking on and contact on, 1000 steps (a steady state: two
  field outputs and the first steps are a few per cent of them, not a sixth); the
  left half moves at 1 cm/s, nothing breaks. Outputs only at the first and last step, so the run-time
  summary at the end gives the explicit step's link-steps per second per rank.
-->
<ParameterList name="fracsim">
  <ParameterList name="Geometry">
    <Parameter name="Type" type="string" value="Regular"/>
    <Parameter name="Thickness" type="double" value="0.1"/>
    <ParameterList name="Regular">
      <Parameter name="Pattern" type="string" value="Triangular"/>
      <Parameter name="Domain" type="Array(double)" value="{0.0, 0.0, 0.2, 0.1732050808}"/>
      <Parameter name="Spacing" type="double" value="0.002"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Material">
    <Parameter name="Young's Modulus" type="double" value="3.0e10"/>
    <Parameter name="Shear Modulus" type="double" value="1.25e10"/>
    <Parameter name="Density" type="double" value="2400.0"/>
  </ParameterList>
  <ParameterList name="Fracture">
    <Parameter name="Enabled" type="bool" value="true"/>
  </ParameterList>
  <ParameterList name="Contact">
    <Parameter name="Enabled" type="bool" value="true"/>
  </ParameterList>
  <ParameterList name="Initial Conditions">
    <ParameterList name="kick">
      <Parameter name="Region" type="Array(double)" value="{0.0, 0.0, 0.1, 0.1732050808}"/>
      <Parameter name="Velocity" type="Array(double)" value="{0.01, 0.0, 0.0}"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Time Integrator">
    <Parameter name="Type" type="string" value="Central Difference"/>
    <Parameter name="Time Step" type="double" value="1.0e-7"/>
    <Parameter name="Final Time" type="double" value="1000.0e-7"/>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Directory" type="string" value="results/triangular_10k_contact"/>
    <Parameter name="Interval" type="int" value="1000000"/>
  </ParameterList>
</ParameterList>
