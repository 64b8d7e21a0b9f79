<!--
  Dynamic tension of a square (the paper's figure 4; docs/model.md, "The paper's examples").

  What it models: a plain-concrete square, 0.1 m x 0.1 m, 0.1 m thick, resting on its bottom face
  (the bottom cells held vertically, the bottom-left one also horizontally) and pulled up by its
  top face, whose cells move up at 0.05 m/s (a prescribed ramp of 2.5e-5 m over 500
  microseconds): the mean strain reaches the failure strain 1e-4 at about 200 microseconds.

  Lattice: random Voronoi cells of mean size 5 mm (about 400 cells), seed 1.
  Material: E = 30 GPa, G = 12.5 GPa, rho = 2400 kg/m^3; tensile failure strain 1e-4 (std dev
  2e-5), rotation threshold 1e-3 rad (std dev 2e-4).
  Scheme: central difference (explicit, no numerical damping), dt = 1e-7 s, to 500
  microseconds.
  Expected: a crack across the square once the strain reaches the failure strain; every link
  that fails sends a stress wave through the lattice, and without numerical damping these
  high-frequency oscillations stay in the response (kinetic and stored energy after the crack).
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
    <ParameterList name="pull">
      <Parameter name="Region" type="Array(double)" value="{0.0, 0.094, 0.1, 0.1}"/>
      <Parameter name="Dofs" type="string" value="v"/>
      <Parameter name="Displacement" type="double" value="2.5e-5"/>
      <ParameterList name="Time Function">
        <Parameter name="Type" type="string" value="Ramp"/>
        <Parameter name="Duration" type="double" value="5.0e-4"/>
      </ParameterList>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Time Integrator">
    <Parameter name="Type" type="string" value="Central Difference"/>
    <Parameter name="Time Step" type="double" value="1.0e-7"/>
    <Parameter name="Final Time" type="double" value="5.0e-4"/>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Directory" type="string" value="results/tension_square"/>
    <Parameter name="Interval" type="int" value="50"/>
    <Parameter name="Tracked Points" type="Array(double)" value="{0.05, 0.1}"/>
    <ParameterList name="Force Displacement">
      <Parameter name="Region" type="Array(double)" value="{0.0, 0.094, 0.1, 0.1}"/>
    </ParameterList>
  </ParameterList>
</ParameterList>
