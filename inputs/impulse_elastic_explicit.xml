<!--
  Elastic impulse test (the paper's figures 5 to 7; docs/model.md), Central Difference variant.

  What it models: the square of tension_square.xml (0.1 m x 0.1 m, 0.1 m thick, resting on its
  bottom face) loaded by 5 kN upwards on its top face, ramped up over 1 ms so that the square
  follows it quasi-statically, held until 2 ms and released in 1 microsecond: the strains stay
  elastic (no link breaks), and the release is an impulse like that of a link failing. After
  it the square vibrates freely: a low-frequency vertical oscillation (physical, must not be
  damped) and high frequencies.

  Lattice: random Voronoi cells of mean size 5 mm (about 400 cells), seed 1.
  Material: E = 30 GPa, G = 12.5 GPa, rho = 2400 kg/m^3; failure strain 1e-4 (std dev 2e-5),
  rotation threshold 1e-3 rad (std dev 2e-4): fracture stays on, and nothing breaks.
  Scheme: central differences at half the critical step (explicit, no numerical damping); to 4 ms.
  Outputs: the displacements of the particle nearest the middle of the top face (tracked.csv,
  the paper's figure 6) and the energies (energy.csv, figure 7).
  Expected: every frequency the release excites stays (the r.m.s. vertical velocity of the top
  particle above 50 kHz stays near 9e-3 m/s) and the energy is conserved (measured balance
  error 2e-11 J of 5.2 mJ). The impulse_elastic*.xml decks differ only in their Time
  Integrator.
-->
<ParameterList name="fracsim">
  <ParameterList name="Geometry">
    <Parameter name="Type" type="string" value="Voronoi"/>
    <Parameter name="Thickness" type="double" value="0.1"/>
    <ParameterList name="Voronoi">
      <Parameter name="Domain" type="Array(double)" value="{0.0, 0.0, 0.1, 0.1}"/>
      <Parameter name="Cell Size" type="double" value="0.005"/>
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
  <ParameterList name="Boundary Conditions">
    <ParameterList name="bottom">
      <Parameter name="Region" type="Array(double)" value="{0.0, 0.0, 0.1, 0.006}"/>
      <Parameter name="Dofs" type="string" value="v"/>
    </ParameterList>
    <ParameterList name="bottom left corner">
      <Parameter name="Region" type="Array(double)" value="{0.0, 0.0, 0.01, 0.006}"/>
      <Parameter name="Dofs" type="string" value="u"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Loads">
    <ParameterList name="elastic load">
      <Parameter name="Region" type="Array(double)" value="{0.0, 0.094, 0.1, 0.1}"/>
      <Parameter name="Total Force" type="Array(double)" value="{0.0, 5.0e3, 0.0}"/>
      <ParameterList name="Time Function">
        <Parameter name="Type" type="string" value="Table"/>
        <Parameter name="Times" type="Array(double)" value="{0.0, 1.0e-3, 2.0e-3, 2.001e-3}"/>
        <Parameter name="Values" type="Array(double)" value="{0.0, 1.0, 1.0, 0.0}"/>
      </ParameterList>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Time Integrator">
    <Parameter name="Type" type="string" value="Central Difference"/>
    <Parameter name="Final Time" type="double" value="4.0e-3"/>
    <ParameterList name="Central Difference">
      <Parameter name="Time Step Fraction" type="double" value="0.5"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Directory" type="string" value="results/impulse_elastic_explicit"/>
    <Parameter name="Interval" type="int" value="30"/>
    <Parameter name="Tracked Interval" type="int" value="1"/>
    <Parameter name="Tracked Points" type="Array(double)" value="{0.05, 0.1}"/>
  </ParameterList>
</ParameterList>
