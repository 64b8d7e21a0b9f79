<!--
  Beam scabbing (the paper's figures 2 and 3; docs/model.md, "The paper's examples").

  What it models: a plain-concrete beam, 0.4 m long, 0.1 m deep and 0.1 m thick, simply supported
  at its two bottom corners (three-point-bending supports), hit at the middle of its upper face by
  a short impulse: a force of 3e4 N on 20 mm of the face (15 MPa) rising in 5 microseconds and
  falling to zero in 5 more. The compressive wave (35 mm long at c = 3.5 km/s) reflects at the
  free bottom face as tension, which exceeds the tensile strength (3 MPa) about half a pulse
  length above that face and spalls it ("scabbing"): cells fall off the bottom face with large
  displacements and rotations.

  Lattice: random Voronoi cells of mean size 2 mm (10 000 cells), seed 1.
  Material: E = 30 GPa, G = 12.5 GPa, rho = 2400 kg/m^3; tensile failure strain 1e-4 (std dev
  2e-5), rotation threshold 1e-3 rad (std dev 2e-4).
  Scheme: central difference (explicit), dt = 1e-7 s, to 1000 microseconds; crack snapshots at
  350, 500 and 1000 microseconds.
  Expected (measured, 10 000 cells, seed 1): the cells under the impact are crushed, a spall crack
  runs parallel to the bottom face about 10 mm above it under the load, and a vertical crack joins
  the two; about 2 700 of the 29 522 links break. By 1000 microseconds the scabbed cells move
  away from the bottom face at up to 1.2 m/s, by up to 1 mm, rotating by up to 0.1 rad; the
  pictures draw displacements ten times larger (Picture Magnification) so that they show.
  A stronger or longer pulse crushes the beam; a pulse of 1e4 N cracks only corners.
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
      <Parameter name="Region" type="Array(double)" value="{0.19, 0.098, 0.21, 0.1}"/>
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
    <Parameter name="Directory" type="string" value="results/scabbing"/>
    <Parameter name="Interval" type="int" value="100"/>
    <Parameter name="Tracked Nodes" type="Array(int)" value="{0}"/>
    <Parameter name="Snapshot Times" type="Array(double)" value="{3.5e-4, 5.0e-4, 1.0e-3}"/>
    <Parameter name="Picture Magnification" type="double" value="10.0"/>
  </ParameterList>
</ParameterList>
